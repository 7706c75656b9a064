# attack: a UTF-8 byte order mark before 'sitesim: 1' is read as plain UTF-8 (a correct result)
# setup: { printf '\357\273\277'; printf 'sitesim: 1\nsite:\n  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]\n'; } > {work}/s.yaml
# args: validate {work}/s.yaml
# exit: 0
# message: ok (0 obstacles, 0 equipment, 0 fleets, 0 workers, 0 activities)
