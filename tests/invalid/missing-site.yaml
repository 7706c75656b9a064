sitesim: 1
name: no site
# expect: 1:1: error: site: missing required key 'site'
