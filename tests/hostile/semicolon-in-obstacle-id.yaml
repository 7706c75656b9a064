# attack: a ';' in an obstacle id makes the ';'-separated obstacle lists of epochs.csv ambiguous
# args: validate {file}
# args: run {file} -o {out} --quiet
# exit: 2
# message: site.obstacles[0].id: id 'hut;shed' must not contain ';'
sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90], C: [50, 10]}
  obstacles:
    - {id: "hut;shed", rect: {min: [40, 40], max: [60, 60]}}
    - {id: hut, rect: {min: [70, 40], max: [80, 60]}}
