sitesim: 1
site: {boundary: [[0,0],[1,0],[1,1]]}

# expect: 3:1: error: the file is not a YAML text file (binary or non-UTF-8 data here)
