#!/bin/sh
# fuzz_regression.sh GLTAPE FILE: a fuzzer's finding (tests/fuzz-regressions/,
# checksums fixed by fuzz/fix_crc.py) replays on soft and dumps to a clean
# end (0), a replay that reports what it could not do faithfully (1) or a
# one-line error (3): never a signal or another status.
set -u
GLTAPE=$1
FILE=$2
for cmd in "replay $FILE --backend soft" "dump $FILE"; do
  # shellcheck disable=SC2086
  "$GLTAPE" $cmd >/dev/null 2>"${TMPDIR:-/tmp}/fuzz-regression.err.$$"
  rc=$?
  # a sanitizer build's report fails the test whatever the exit status
  if grep -q 'runtime error:\|AddressSanitizer\|ThreadSanitizer' "${TMPDIR:-/tmp}/fuzz-regression.err.$$"; then
    cat "${TMPDIR:-/tmp}/fuzz-regression.err.$$"
    rm -f "${TMPDIR:-/tmp}/fuzz-regression.err.$$"
    echo "gltape $cmd: sanitizer report"
    exit 1
  fi
  errs=$(grep -cv '^note: \|^not faithful: \|^replay on soft was not faithful' "${TMPDIR:-/tmp}/fuzz-regression.err.$$")
  rm -f "${TMPDIR:-/tmp}/fuzz-regression.err.$$"
  case $rc in
    0 | 1) ;;
    3) [ "$errs" -le 1 ] || { echo "gltape $cmd: $errs error lines (one expected)"; exit 1; } ;;
    *) echo "gltape $cmd: exit status $rc"; exit 1 ;;
  esac
done
echo "ok: $FILE"
