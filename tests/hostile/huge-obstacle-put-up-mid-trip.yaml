# attack: a 1.8 km x 1.8 km obstacle and a 2 km fence put up while trips walk: the stand-in disks that cover them must stay bounded in number, time and memory
# args: run {file} -o {out} --quiet
# exit: 0
# timeout: 60
sitesim: 2
site:
  boundary: [[0, 0], [2000, 0], [2000, 2000], [0, 2000]]
  points: {a: [50, 1000], b: [1950, 1000], c: [50, 50], d: [1950, 50]}
  obstacles:
    - {id: block, rect: {min: [100, 100], max: [1900, 1900]}, initially: absent}
    - id: long-fence
      initially: absent
      polygon: [[20, 20], [1980, 20], [1980, 22], [20, 22]]
workers:
  - id: crew
    radius: 0.5
    speed: 1.5
    trips:
      - {from: a, to: b, every: 30, start: 0, until: 300}
      - {from: c, to: d, every: 30, start: 0, until: 300}
activities:
  - {id: wait, duration: 20}
  - {id: put-up, after: [wait], duration: 1h, layout: {add: [block, long-fence]}}
planning: {sample_spacing: 20}
run: {horizon: 3h}
