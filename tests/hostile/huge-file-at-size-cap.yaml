# attack: a scenario padded with comments to just under the 16 MiB cap is still read, within 1 GiB
# setup: { printf 'sitesim: 1\nsite:\n  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]\n'; yes '# padding padding padding padding padding padding padding padding' | head -c 16776000; echo; } > {work}/big.yaml
# args: validate {work}/big.yaml
# exit: 0
# message: ok (0 obstacles, 0 equipment, 0 fleets, 0 workers, 0 activities)
# memory: 1024
# timeout: 60
