#!/usr/bin/env bash
# A stand-in for sitesim that misbehaves on request, for run_case_selftest.sh:
#   fake_sitesim.sh BEHAVIOUR [ARGS...]
case "$1" in
  ok) echo "s.yaml:1:1: error: a clear message"; exit 2 ;;
  ok0) echo "done"; exit 0 ;;
  limits) echo "vlimit=$(ulimit -v)"; exit 0 ;;          # shows the memory limit applied
  args) shift; printf '[%s]' "$@"; echo; exit 0 ;;        # shows the argument split
  segv) kill -SEGV $$ ;;
  abort) echo "terminate called after throwing"; kill -ABRT $$ ;;
  sleep) sleep 30; exit 2 ;;
  wrong-exit) echo "s.yaml:1:1: error: a clear message"; exit 1 ;;
  no-message) echo "something else"; exit 2 ;;
  internal) echo "error: $2"; exit 2 ;;                   # prints the marker given
  clobber) f=${2#--json=}; rm -f "$f" && echo replaced > "$f"; exit 0 ;;  # replaces a special file
  *) echo "fake_sitesim: unknown behaviour '$1'" >&2; exit 99 ;;
esac
