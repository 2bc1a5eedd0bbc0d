/*
 * fail_write.c - libcapture-test-fail-write.so, a fault injector for the
 * capture tests: preloaded after the shim, it makes every write to a file
 * whose name ends in ".gltape" fail with EIO once FAIL_WRITE_AFTER bytes
 * (default 65536) have gone to such files. Other writes pass through.
 */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/uio.h>
#include <unistd.h>

static long long written;

static int is_trace(int fd) {
  char link[64], path[4096];
  snprintf(link, sizeof link, "/proc/self/fd/%d", fd);
  ssize_t n = readlink(link, path, sizeof path - 1);
  if (n < 7) return 0;
  path[n] = 0;
  return strcmp(path + n - 7, ".gltape") == 0;
}

static int over(int fd, size_t n) {
  if (!is_trace(fd)) return 0;
  const char* e = getenv("FAIL_WRITE_AFTER");
  long long limit = e ? atoll(e) : 65536;
  if (written + (long long)n > limit) {
    errno = EIO;
    return 1;
  }
  written += (long long)n;
  return 0;
}

ssize_t write(int fd, const void* buf, size_t n) {
  static ssize_t (*real)(int, const void*, size_t);
  if (!real) real = (ssize_t(*)(int, const void*, size_t))dlsym(RTLD_NEXT, "write");
  return over(fd, n) ? -1 : real(fd, buf, n);
}

ssize_t pwrite(int fd, const void* buf, size_t n, off_t off) {
  static ssize_t (*real)(int, const void*, size_t, off_t);
  if (!real) real = (ssize_t(*)(int, const void*, size_t, off_t))dlsym(RTLD_NEXT, "pwrite");
  return over(fd, n) ? -1 : real(fd, buf, n, off);
}

ssize_t pwrite64(int fd, const void* buf, size_t n, off_t off) {
  static ssize_t (*real)(int, const void*, size_t, off_t);
  if (!real) real = (ssize_t(*)(int, const void*, size_t, off_t))dlsym(RTLD_NEXT, "pwrite64");
  return over(fd, n) ? -1 : real(fd, buf, n, off);
}

ssize_t writev(int fd, const struct iovec* iov, int cnt) {
  static ssize_t (*real)(int, const struct iovec*, int);
  if (!real) real = (ssize_t(*)(int, const struct iovec*, int))dlsym(RTLD_NEXT, "writev");
  size_t n = 0;
  for (int i = 0; i < cnt; i++) n += iov[i].iov_len;
  return over(fd, n) ? -1 : real(fd, iov, cnt);
}
