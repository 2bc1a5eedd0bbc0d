/*
 * obj.c - the OBJ loader of obj.h: two passes over the file are avoided by
 * growing arrays; the mesh is flattened to triangles so drawing it is one
 * glBegin(GL_TRIANGLES) with a glNormal3fv/glVertex3fv pair per vertex.
 */
#define _POSIX_C_SOURCE 200809L /* strtok_r, clock_gettime, pthread barriers */
#include "obj.h"

#include <GL/gl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifndef GLTAPE_ASSET_DIR
#define GLTAPE_ASSET_DIR "traces/assets"
#endif

typedef struct FloatArray {
  float* data;
  int count; /* floats in use */
  int capacity;
} FloatArray;

static int push3(FloatArray* a, float x, float y, float z) {
  if (a->count + 3 > a->capacity) {
    int capacity = a->capacity ? a->capacity * 2 : 256;
    float* data = realloc(a->data, (size_t)capacity * sizeof *data);
    if (!data) return 0;
    a->data = data;
    a->capacity = capacity;
  }
  a->data[a->count++] = x;
  a->data[a->count++] = y;
  a->data[a->count++] = z;
  return 1;
}

/* Turns a 1-based (or negative, relative) OBJ index into a 0-based one. */
static int resolve_index(long index, int count) {
  if (index > 0 && index <= count) return (int)index - 1;
  if (index < 0 && -index <= count) return count + (int)index;
  return -1;
}

/* Parses one "v/t/n" corner; *n is -1 when the corner has no normal. */
static int parse_corner(const char* text, int vertex_count, int normal_count, int* v, int* n) {
  char* end = NULL;
  *v = resolve_index(strtol(text, &end, 10), vertex_count);
  *n = -1;
  if (*v < 0) return 0;
  if (*end == '/') {
    const char* p = end + 1;
    if (*p != '/') strtol(p, &end, 10); /* texture coordinate: unused */
    else end = (char*)p;
    if (*end == '/') {
      p = end + 1;
      long ni = strtol(p, &end, 10);
      if (end != p) *n = resolve_index(ni, normal_count);
    }
  }
  return 1;
}

static void face_normal(const float* a, const float* b, const float* c, float* out) {
  float u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  float w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  out[0] = u[1] * w[2] - u[2] * w[1];
  out[1] = u[2] * w[0] - u[0] * w[2];
  out[2] = u[0] * w[1] - u[1] * w[0];
  float len = sqrtf(out[0] * out[0] + out[1] * out[1] + out[2] * out[2]);
  if (len > 0.0f) {
    out[0] /= len;
    out[1] /= len;
    out[2] /= len;
  }
}

int obj_load(const char* path, ObjMesh* mesh) {
  memset(mesh, 0, sizeof *mesh);
  FILE* file = fopen(path, "r");
  if (!file) {
    fprintf(stderr, "obj_load: cannot open %s\n", path);
    return 0;
  }
  FloatArray vertices = {0}, normals = {0}, out_pos = {0}, out_nrm = {0};
  char line[1024];
  int ok = 1;
  while (ok && fgets(line, sizeof line, file)) {
    float x, y, z;
    if (strncmp(line, "v ", 2) == 0 && sscanf(line + 2, "%f %f %f", &x, &y, &z) == 3) {
      ok = push3(&vertices, x, y, z);
    } else if (strncmp(line, "vn ", 3) == 0 && sscanf(line + 3, "%f %f %f", &x, &y, &z) == 3) {
      ok = push3(&normals, x, y, z);
    } else if (strncmp(line, "f ", 2) == 0) {
      int v[64], n[64], corners = 0;
      char* save = NULL;
      for (char* tok = strtok_r(line + 2, " \t\r\n", &save); tok && corners < 64;
           tok = strtok_r(NULL, " \t\r\n", &save)) {
        if (!parse_corner(tok, vertices.count / 3, normals.count / 3, &v[corners], &n[corners])) {
          fprintf(stderr, "obj_load: %s: bad face corner '%s'\n", path, tok);
          ok = 0;
          break;
        }
        corners++;
      }
      /* A polygon becomes a fan of triangles (0, i, i+1). */
      for (int i = 1; ok && i + 1 < corners; i++) {
        int tri[3] = {0, i, i + 1};
        const float* p[3];
        for (int k = 0; k < 3; k++) p[k] = &vertices.data[3 * v[tri[k]]];
        float flat[3];
        face_normal(p[0], p[1], p[2], flat);
        for (int k = 0; k < 3 && ok; k++) {
          const float* nn = n[tri[k]] >= 0 ? &normals.data[3 * n[tri[k]]] : flat;
          ok = push3(&out_pos, p[k][0], p[k][1], p[k][2]) && push3(&out_nrm, nn[0], nn[1], nn[2]);
        }
      }
    }
  }
  fclose(file);
  free(vertices.data);
  free(normals.data);
  if (!ok || out_pos.count == 0) {
    if (ok) fprintf(stderr, "obj_load: %s has no faces\n", path);
    free(out_pos.data);
    free(out_nrm.data);
    return 0;
  }
  mesh->triangle_count = out_pos.count / 9;
  mesh->positions = out_pos.data;
  mesh->normals = out_nrm.data;
  return 1;
}

void obj_draw(const ObjMesh* mesh) {
  glBegin(GL_TRIANGLES);
  for (int i = 0; i < mesh->triangle_count * 3; i++) {
    glNormal3fv(&mesh->normals[3 * i]);
    glVertex3fv(&mesh->positions[3 * i]);
  }
  glEnd();
}

void obj_free(ObjMesh* mesh) {
  free(mesh->positions);
  free(mesh->normals);
  memset(mesh, 0, sizeof *mesh);
}

const char* asset_path(const char* name) {
  static char path[4096];
  const char* dir = getenv("GLTAPE_ASSET_DIR");
  if (!dir || !*dir) dir = GLTAPE_ASSET_DIR;
  snprintf(path, sizeof path, "%s/%s", dir, name);
  return path;
}
