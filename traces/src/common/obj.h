/*
 * obj.h - a small Wavefront OBJ loader for the corpus.
 *
 * Usage:
 *     ObjMesh mesh;
 *     if (!obj_load(asset_path("house.obj"), &mesh)) exit(1);
 *     obj_draw(&mesh);        // glBegin(GL_TRIANGLES) ... glEnd()
 *     obj_free(&mesh);
 *
 * Reads `v`, `vn` and `f` lines (faces of any size, fanned into triangles;
 * `v`, `v/t`, `v//n` and `v/t/n` forms; negative indices count from the
 * end). Other lines are ignored. Faces without normals get the face normal.
 */
#ifndef OBJ_H
#define OBJ_H

typedef struct ObjMesh {
  int triangle_count;
  float* positions; /* 9 floats per triangle */
  float* normals;   /* 9 floats per triangle */
} ObjMesh;

int obj_load(const char* path, ObjMesh* mesh);
void obj_draw(const ObjMesh* mesh);
void obj_free(ObjMesh* mesh);

/* Full path of a file in traces/assets (or in $GLTAPE_ASSET_DIR if set). */
const char* asset_path(const char* name);

#endif
