sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
run:
	seed: 3
# expect: 5:1: error: YAML syntax error: tab character in the indentation (YAML indents with spaces only)
