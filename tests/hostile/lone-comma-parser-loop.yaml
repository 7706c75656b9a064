# attack: a lone comma after a document: yaml-cpp 0.7 returns an empty document at the same place forever and LoadAll allocates without end
# args: validate {file}
# args: run {file} -o {out} --quiet
# exit: 2
# message: YAML syntax error: unexpected character (no document starts here)
# timeout: 20
# memory: 1024
[a, b]
,
