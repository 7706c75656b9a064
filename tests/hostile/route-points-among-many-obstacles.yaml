# attack: a 10,000-point route among 19,600 obstacles (1.3 MB, generated): every point and leg was tested against every obstacle (about 2e8 tests, a minute); an R-tree of the obstacles' boxes leaves a handful each
# setup: awk -f {dir}/route-points-among-many-obstacles.awk > {work}/grid.yaml
# args: validate {work}/grid.yaml
# exit: 0
# message: ok (19600 obstacles, 1 equipment
# timeout: 20
sitesim: 1
