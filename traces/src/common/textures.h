/*
 * textures.h - procedural texture images (no image files in the corpus).
 *
 * Each function fills a caller-owned buffer of size*size texels, rows from
 * the bottom up as glTexImage2D expects. size must be a power of two.
 *
 *     GLubyte image[64 * 64 * 3];
 *     texture_checkerboard_rgb(image, 64, 8, red, white);
 *     glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 64, 64, 0, GL_RGB, GL_UNSIGNED_BYTE, image);
 */
#ifndef TEXTURES_H
#define TEXTURES_H

#include <GL/gl.h>

/* Checkerboard of `cell`-texel squares in colours a and b (RGB, 3 bytes each). */
void texture_checkerboard_rgb(GLubyte* rgb, int size, int cell, const GLubyte a[3], const GLubyte b[3]);

/* Red grows left to right, green bottom to top, blue is constant. */
void texture_gradient_rgb(GLubyte* rgb, int size, GLubyte blue);

/* RGBA: white disc of opaque texels on transparent coloured background. */
void texture_disc_rgba(GLubyte* rgba, int size, const GLubyte background[3]);

/* Bricks: `rows` rows of offset bricks with grey mortar. */
void texture_bricks_rgb(GLubyte* rgb, int size, int rows);

#endif
