/*
 * stack_scene.h - the modelview-stack scene of the positioning lesson, shared
 * by scene-positioning and scene-projection (which shows it under two
 * projections).
 *
 *     stack_scene_init();             // once: loads the OBJ mesh, sets up lighting
 *     gluPerspective(...);            // any projection
 *     stack_scene_draw();             // modelview is reset and the objects drawn
 */
#ifndef STACK_SCENE_H
#define STACK_SCENE_H

/* Returns 0 (after a message) when the mesh cannot be loaded. */
int stack_scene_init(void);
void stack_scene_draw(void);

#endif
