# attack: a 17 MB scenario (valid YAML: a scenario and 17 MB of comments), generated at test time
# setup: { printf 'sitesim: 1\nsite:\n  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]\n'; yes '# padding padding padding padding padding padding padding padding' | head -c 17000000; } > {work}/big.yaml
# args: validate {work}/big.yaml
# args: run {work}/big.yaml -o {out}
# exit: 2
# message: the file is too large (17000070 bytes; the limit is 16 MiB)
# memory: 512
# timeout: 30
