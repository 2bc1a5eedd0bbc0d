// Scenes written once against GLApi and rendered on both implementations.
#pragma once
#include <string>
#include <vector>

#include "backend.h"

struct Scene {
  std::string name;
  int w, h;
  SceneFn fn;
  int max_color_mismatch;  // allowed failing pixels vs Mesa (-1: 0.05% of the image)
};

const std::vector<Scene>& all_scenes();
