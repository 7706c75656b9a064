#!/usr/bin/env bash
# Runs one hostile-corpus case (tests/hostile/README.md describes the format):
#
#   run_case.sh SITESIM CASEFILE WORKDIR
#
# SITESIM is the executable under test, CASEFILE a corpus file, WORKDIR a
# scratch directory for this case (emptied first; created when missing).
# Exit 0 when every `# args:` run behaves as declared, 1 with a message
# saying which run failed and why, 2 when the case file itself is malformed.
set -uo pipefail

if [ $# -ne 3 ]; then
  echo "usage: run_case.sh SITESIM CASEFILE WORKDIR" >&2
  exit 2
fi
sitesim=$(readlink -f -- "$1")
casefile=$(readlink -f -- "$2")
work=$(readlink -m -- "$3")
name=$(basename -- "$casefile")

# Output that betrays an internal error instead of a user-facing message.
internal_markers=(bad_alloc 'std::' json.exception stod 'terminate called' Assertion)

malformed() { echo "hostile case $name: malformed case file: $*" >&2; exit 2; }
failures=0
fail() { echo "hostile case $name: FAIL: $*" >&2; failures=$((failures + 1)); }

# --- header: the leading block of '#' lines -------------------------------
# exit:/message: lines are recorded with the group they follow: group k is
# the k-th args: line (0 = before any args: line).
args_lines=(); exits=(); exit_groups=(); messages=(); message_groups=(); setups=()
timeout_s=60; memory_mib=2048
[ -f "$casefile" ] || malformed "no such file: $2"
while IFS= read -r line || [ -n "$line" ]; do
  line=${line%$'\r'}
  case "$line" in
    '#'*) ;;
    *) break ;;
  esac
  body=${line#\#}; body=${body# }
  key=${body%%:*}; value=${body#*:}; value=${value# }
  [ "$key" = "$body" ] && continue  # a comment line without 'key:'
  case "$key" in
    args) args_lines+=("$value") ;;
    exit) exits+=("$value"); exit_groups+=("${#args_lines[@]}") ;;
    message) messages+=("$value"); message_groups+=("${#args_lines[@]}") ;;
    setup) setups+=("$value") ;;
    timeout) timeout_s=$value ;;
    memory) memory_mib=$value ;;
    attack) ;;
  esac
done < "$casefile"

runs=${#args_lines[@]}
((runs)) || malformed "no '# args:' line in the leading comment block"
((${#exits[@]})) || malformed "no '# exit:' line"
for v in "${exits[@]}" "$timeout_s" "$memory_mib"; do
  [[ "$v" =~ ^[0-9]+$ ]] || malformed "'$v' is not a whole number (exit, timeout, memory)"
done

# Two layouts. Interleaved: each args: line is followed by its own exit: (and
# message: lines), as soon as any args: line but the last has one. Shared: all
# args: lines first, then one exit: for all runs (or one per run, in order)
# and message: lines that every run must print. Lines before the first args:
# apply to every run in both layouts.
interleaved=0
for g in "${exit_groups[@]}" "${message_groups[@]}"; do
  if ((g > 0 && g < runs)); then interleaved=1; fi
done
run_exit=(); run_messages=()
for ((r = 1; r <= runs; r++)); do
  mine=(); global=(); msgs=""
  for k in "${!exits[@]}"; do
    g=${exit_groups[$k]}
    if ((g == 0)); then global+=("${exits[$k]}")
    elif ((interleaved ? g == r : 1)); then mine+=("${exits[$k]}"); fi
  done
  if ((interleaved)); then
    ((${#mine[@]} <= 1)) || malformed "args line $r has ${#mine[@]} '# exit:' lines"
    ((${#mine[@]})) || mine=("${global[@]}")
    ((${#mine[@]} == 1)) || malformed "args line $r has no '# exit:' line (put one after it)"
    run_exit+=("${mine[0]}")
  else
    mine+=("${global[@]}")
    if ((${#mine[@]} == 1)); then run_exit+=("${mine[0]}")
    elif ((${#mine[@]} == runs)); then run_exit+=("${mine[$((r - 1))]}")
    else malformed "${#mine[@]} '# exit:' lines for $runs '# args:' lines (give one, or one per args line)"; fi
  fi
  for k in "${!messages[@]}"; do
    g=${message_groups[$k]}
    if ((g == 0 || !interleaved || g == r)); then msgs+="${messages[$k]}"$'\n'; fi
  done
  run_messages+=("$msgs")
done

# --- scratch directory ----------------------------------------------------
# Only a directory this script created (it holds the marker) is ever emptied.
if [ -e "$work" ]; then
  [ -f "$work/.hostile-workdir" ] || malformed "WORKDIR $work exists and was not made by run_case.sh"
  rm -rf -- "$work"
fi
mkdir -p -- "$work/work" && touch "$work/.hostile-workdir" || malformed "cannot create $work"

# Placeholders: {file} the case file, {dir} its directory, {work} a scratch
# directory that exists (setup lines write there), {out} a fresh path per run
# that does not exist yet, {sitesim} the executable under test.
substitute() {  # substitute TEXT OUT QUOTE(0|1)
  local text=$1 f=$casefile d w=$work/work o=$2 x=$sitesim
  d=$(dirname -- "$casefile")
  if [ "$3" = 1 ]; then
    f=$(printf %q "$f"); d=$(printf %q "$d"); w=$(printf %q "$w"); o=$(printf %q "$o"); x=$(printf %q "$x")
  fi
  text=${text//\{file\}/$f}; text=${text//\{dir\}/$d}; text=${text//\{work\}/$w}
  text=${text//\{out\}/$o}; text=${text//\{sitesim\}/$x}
  printf '%s' "$text"
}

for s in "${setups[@]}"; do
  cmd=$(substitute "$s" "$work/out.setup" 1)
  if ! (cd "$work/work" && bash -c "$cmd") > "$work/setup.log" 2>&1; then
    malformed "setup line failed: $s: $(tail -n 5 "$work/setup.log")"
  fi
done

# The file type of every argument (and of its value after '=') that names an
# existing path, with and without following symlinks.
path_types() {
  local a p
  for a in "$@"; do
    for p in "$a" "${a#*=}"; do
      if [ -n "$p" ] && { [ -e "$p" ] || [ -L "$p" ]; }; then
        printf '%s\t%s\t%s\n' "$p" "$(stat -c %F -- "$p")" "$(stat -L -c %F -- "$p" 2>/dev/null)"
      fi
    done
  done | sort -u
}
is_special() { case "$1" in "regular file" | "regular empty file" | directory | "") return 1 ;; esac; }

signal_name() { kill -l "$1" 2>/dev/null | sed 's/^/SIG/' || echo "signal $1"; }

# --- the runs ---------------------------------------------------------------
i=0
for spec in "${args_lines[@]}"; do
  i=$((i + 1))
  want=${run_exit[$((i - 1))]}
  out="$work/out.$i"; log="$work/run.$i.log"
  # Split like a shell command line (quotes work; no variables, no globbing).
  words=()
  if ! mapfile -d '' words < <(printf '%s' "$spec" | xargs printf '%s\0' 2>/dev/null); then
    malformed "cannot split args line: $spec"
  fi
  argv=()
  for w in "${words[@]}"; do argv+=("$(substitute "$w" "$out" 0)"); done
  label="run $i (sitesim ${spec})"

  before=$(path_types "${argv[@]}")
  (cd "$work/work" && ulimit -v $((memory_mib * 1024)) &&
   exec timeout -k 5 "$timeout_s" "$sitesim" "${argv[@]}") < /dev/null > "$log" 2>&1
  rc=$?

  if [ "$rc" -eq 124 ]; then
    fail "$label: timed out after ${timeout_s} s"
  elif [ "$rc" -gt 128 ]; then
    fail "$label: ended by $(signal_name $((rc - 128))) (rc $rc)"
  elif [ "$rc" -ne "$want" ]; then
    fail "$label: exit code $rc, expected $want"
  fi
  while IFS= read -r m; do
    [ -z "$m" ] || grep -qF -- "$m" "$log" || fail "$label: message fragment not in stdout+stderr: '$m'"
  done <<< "${run_messages[$((i - 1))]}"
  for m in "${internal_markers[@]}"; do
    grep -qF -- "$m" "$log" && fail "$label: output contains the internal marker '$m'"
  done
  while IFS=$'\t' read -r p type_before ltype_before; do
    [ -n "$p" ] || continue
    if is_special "$type_before" || is_special "$ltype_before"; then
      now="$(stat -c %F -- "$p" 2>/dev/null)"; lnow="$(stat -L -c %F -- "$p" 2>/dev/null)"
      if [ "$now" != "$type_before" ] || [ "$lnow" != "$ltype_before" ]; then
        fail "$label: '$p' was a ${ltype_before:-$type_before} and is now ${lnow:-${now:-gone}}"
      fi
    fi
  done <<< "$before"
  if ((failures)); then
    echo "--- output of $label (last 20 lines; all in $log):" >&2
    tail -n 20 "$log" >&2
    exit 1
  fi
done
echo "hostile case $name: ok ($runs run(s))"
