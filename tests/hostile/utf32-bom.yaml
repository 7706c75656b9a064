# attack: a scenario in UTF-32 text with a byte order mark (generated with iconv)
# setup: printf 'sitesim: 1\nsite:\n  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]\n' | iconv -f UTF-8 -t UTF-32 > {work}/s.yaml
# args: validate {work}/s.yaml
# args: run {work}/s.yaml -o {out}
# exit: 2
# message: s.yaml:1:1: error: the file is not a YAML text file (binary or non-UTF-8 data here)
