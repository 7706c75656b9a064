# doc_block FILE NAME: prints the fenced code block that follows the line
# `<!-- tested: NAME ... -->` in FILE (docs/sweeps.md marks the scripts the
# cluster tests run so). Fails when the marker is missing, repeated or not
# followed by a ``` block: the test then says so instead of running nothing.
doc_block() {
  local file=$1 name=$2 n
  n=$(grep -c -- "^<!-- tested: $name[ >]" "$file" || true)
  if [ "$n" != 1 ]; then
    echo "$file: expected exactly one '<!-- tested: $name' marker, found $n" >&2
    return 1
  fi
  awk -v name="$name" '
    index($0, "<!-- tested: " name) == 1 { armed = 1; next }
    armed && !inside && /^```/ { inside = 1; next }
    armed && !inside && NF { exit 2 }
    inside && /^```/ { found = 1; exit 0 }
    inside { print }
    END { if (!found) exit 2 }' "$file" || {
    echo "$file: the '<!-- tested: $name' marker is not followed by a complete \`\`\` block" >&2
    return 1
  }
}

# The sweep a doc command runs, without --shard and -o: the reference run on
# one machine is `sitesim <these words> -o REF`. Reads one invocation's
# arguments, one per line, as the sitesim shim (record_args) saved them.
sweep_words_without_shard() {
  local skip_next=0 w
  while IFS= read -r w; do
    if [ "$skip_next" = 1 ]; then skip_next=0; continue; fi
    case "$w" in
      --shard|-o|--output) skip_next=1 ;;
      --shard=*|--output=*|--resume) ;;
      *) printf '%s\n' "$w" ;;
    esac
  done
}

# A directory with a `sitesim` that only records its arguments (one file per
# call, one argument a line) into $1/calls/: running a doc block with it first
# tells the test which sweep the block runs, from the block itself.
make_recording_shim() {
  local dir=$1
  mkdir -p "$dir/bin" "$dir/calls"
  cat >"$dir/bin/sitesim" <<SHIM
#!/bin/bash
f=\$(mktemp "$dir/calls/call.XXXXXX")
printf '%s\n' "\$@" >"\$f"
SHIM
  chmod +x "$dir/bin/sitesim"
}
