- sitesim: 1
# expect: 1:1: error: expected a scenario map starting with 'sitesim: 1', found a list of 1
