# attack: a 20 km long, 1 m thin diagonal sliver put up while trips walk: tiny area, huge bounding box; the cover of the polygon at the instant it appears must stay bounded in size and time
# args: run {file} -o {out} --quiet
# exit: 0
# timeout: 60
sitesim: 2
site:
  boundary: [[0, 0], [15000, 0], [15000, 15000], [0, 15000]]
  points: {a: [7000, 7600], b: [7600, 7000]}
  obstacles:
    - id: sliver
      initially: absent
      polygon: [[100, 101], [14900, 14901], [14901, 14900], [101, 100]]
workers:
  - id: crew
    radius: 0.5
    speed: 1.5
    trips:
      - {from: a, to: b, every: 60, start: 0, until: 300}
activities:
  - {id: wait, duration: 20}
  - {id: put-up, after: [wait], duration: 1h, layout: {add: [sliver]}}
planning: {sample_spacing: 200}
run: {horizon: 3h}
