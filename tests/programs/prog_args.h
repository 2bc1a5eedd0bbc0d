/*
 * prog_args.h - the tiny argument parser the capture test programs share.
 * Header-only so each program stays one file plus this.
 *
 *     int frames = 3;
 *     for (int i = 1; i < argc; i++)
 *         if (!prog_int_option(argc, argv, &i, "--frames", &frames, 1))
 *             return prog_usage(argv[0], "[--frames N]");
 */
#ifndef PROG_ARGS_H
#define PROG_ARGS_H

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* If argv[*i] is `name N` or `name=N` (N >= minimum), stores N, advances *i
 * past the value and returns 1; otherwise returns 0. */
static inline int prog_int_option(int argc, char** argv, int* i, const char* name, int* value, int minimum) {
  size_t n = strlen(name);
  const char* text = NULL;
  if (strcmp(argv[*i], name) == 0 && *i + 1 < argc) text = argv[++*i];
  else if (strncmp(argv[*i], name, n) == 0 && argv[*i][n] == '=') text = argv[*i] + n + 1;
  else return 0;
  char* end = NULL;
  long v = strtol(text, &end, 10);
  if (end == text || *end != '\0' || v < minimum || v > 1000000000L) {
    fprintf(stderr, "%s: bad value '%s'\n", name, text);
    exit(2);
  }
  *value = (int)v;
  return 1;
}

static inline int prog_usage(const char* program, const char* options) {
  fprintf(stderr, "usage: %s %s\n", program, options);
  return 2;
}

#endif
