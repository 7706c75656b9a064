# expect: error: the file holds no YAML document (expected a scenario map starting with 'sitesim: 1')
