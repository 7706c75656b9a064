#!/usr/bin/env bash
# Proves that run_case.sh catches every failure kind and passes a correct run:
# each case below runs against fake_sitesim.sh, and the runner's exit code and
# its reason are compared with what the case should give.
#
#   run_case_selftest.sh RUN_CASE FAKE_SITESIM WORKDIR
set -uo pipefail
runner=$1; fake=$2; work=$3
rm -rf -- "$work"; mkdir -p -- "$work/cases"
errors=0

# expect NAME RUNNER_RC REASON HEADER-LINES...: the runner gives RUNNER_RC and
# prints REASON (a fragment) for a case file made of the header lines.
expect() {
  local name=$1 want_rc=$2 reason=$3; shift 3
  local file="$work/cases/$name.yaml"
  printf '%s\n' "$@" "sitesim: 1" > "$file"
  "$runner" "$fake" "$file" "$work/runs/$name" > "$work/$name.log" 2>&1
  local rc=$?
  if [ "$rc" -ne "$want_rc" ] || ! grep -qF -- "$reason" "$work/$name.log"; then
    echo "selftest $name: runner gave rc $rc (want $want_rc) and this output (want '$reason'):"
    sed 's/^/  | /' "$work/$name.log"
    errors=$((errors + 1))
  else
    echo "selftest $name: ok (rc $rc, '$reason')"
  fi
}

# Correct runs pass.
expect pass 0 "ok (1 run(s))" "# attack: a clear refusal" "# args: ok {file}" "# exit: 2" \
  "# message: a clear message"
expect pass-exit0 0 "ok (2 run(s))" "# args: ok0 {file}" "# args: ok {file}" "# exit: 0" "# exit: 2"
expect memory-applied 0 "ok" "# args: limits" "# exit: 0" "# memory: 64" "# message: vlimit=65536"
expect memory-default 0 "ok" "# args: limits" "# exit: 0" "# message: vlimit=2097152"
expect split 0 "ok" "# args: args \"a b\" '' {out}x" "# exit: 0" "# message: [a b][][$work/runs/split/out.1x]"
expect placeholders 0 "ok" "# args: args {dir} {work}" "# exit: 0" \
  "# message: [$work/cases][$work/runs/placeholders/work]"
expect setup 0 "ok" "# setup: mkfifo {work}/fifo && {sitesim} ok0 > {work}/made" "# args: ok0 {work}/fifo" \
  "# args: args {work}/made" "# exit: 0"

# Interleaved layout: each args: line followed by its own exit: and message: lines.
expect interleaved 0 "ok (2 run(s))" "# args: ok0 {file}" "# exit: 0" "# message: done" \
  "# args: ok {file}" "# exit: 2" "# message: a clear message"
expect interleaved-global-message 0 "ok (2 run(s))" "# message: e" "# args: ok0 {file}" "# exit: 0" \
  "# args: ok {file}" "# exit: 2"

# Every failure kind fails.
expect segfault 1 "ended by SIGSEGV" "# args: segv {file}" "# exit: 2"
expect abort 1 "ended by SIGABRT" "# args: abort {file}" "# exit: 2"
expect timeout 1 "timed out after 1 s" "# args: sleep {file}" "# exit: 2" "# timeout: 1"
expect wrong-exit 1 "exit code 1, expected 2" "# args: wrong-exit {file}" "# exit: 2"
expect second-run-wrong 1 "run 2 (sitesim ok {file}): exit code 2, expected 0" \
  "# args: ok0 {file}" "# args: ok {file}" "# exit: 0"
expect missing-message 1 "message fragment not in stdout+stderr: 'a clear message'" \
  "# args: no-message {file}" "# exit: 2" "# message: a clear message"
for printed in bad_alloc std::length_error json.exception stod "terminate called" Assertion; do
  marker=${printed%length_error}
  expect "internal-${printed//[^a-z]/}" 1 "internal marker '$marker'" "# args: internal '$printed'" "# exit: 2"
done
expect clobbered-fifo 1 "was a fifo and is now regular file" "# setup: mkfifo {work}/fifo" \
  "# args: clobber {work}/fifo" "# exit: 0"
expect clobbered-via-option 1 "was a fifo and is now regular file" "# setup: mkfifo {work}/fifo" \
  "# args: clobber --json={work}/fifo" "# exit: 0"

expect interleaved-wrong-exit 1 "run 2 (sitesim ok0 {file}): exit code 0, expected 2" \
  "# args: ok0 {file}" "# exit: 0" "# args: ok0 {file}" "# exit: 2"
expect interleaved-own-message 1 "run 1 (sitesim ok0 {file}): message fragment not in stdout+stderr: 'a clear message'" \
  "# args: ok0 {file}" "# exit: 0" "# message: a clear message" "# args: ok {file}" "# exit: 2"

# Malformed cases are reported, not passed.
expect no-args 2 "no '# args:' line" "# exit: 2"
expect no-exit 2 "no '# exit:' line" "# args: ok {file}"
expect bad-exit-count 2 "2 '# exit:' lines for 3" "# args: ok" "# args: ok" "# args: ok" "# exit: 2" "# exit: 2"
expect interleaved-global-missing 1 "run 1 (sitesim ok0 {file}): message fragment not in stdout+stderr: 'clear'" "# message: clear" \
  "# args: ok0 {file}" "# exit: 0" "# args: ok {file}" "# exit: 2"
expect interleaved-no-exit 2 "args line 2 has no '# exit:' line" "# args: ok0" "# exit: 0" "# message: done" "# args: ok"
expect setup-fails 2 "setup line failed" "# setup: false" "# args: ok" "# exit: 2"

if ((errors)); then echo "run_case.sh selftest: $errors case(s) wrong"; exit 1; fi
echo "run_case.sh selftest: all cases behave"
