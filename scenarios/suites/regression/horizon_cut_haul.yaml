sitesim: 1
name: cut haul
description: >
  A run cut short by run.horizon. Prep (100 s), then two trucks haul through
  one loader (load 20 s; return 5 s + 4 s + 5 s = 14 s < 20 s, so the loader
  never idles and no event ties), then cleanup. The horizon 1110 s cuts the
  haul: by hand (times from the haul's start at 100), truck A loads
  [40j, 40j+20], drives back to 40j+34, waits 6 s; truck B waits [0, 20],
  loads [40j+20, 40j+40], drives back to 40j+54, waits 6 s. So 49 cycles
  complete, prep finishes at 100 and the run does not finish.
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {pit: [10, 50], dump: [60, 50]}
resources: {loader: {capacity: 1}}
fleets:
  - id: trucks
    count: 2
    radius: 2
    speed: 10
    start_at: pit
    cycle:
      - {use: loader, duration: 20}
      - {travel: [pit, dump]}
      - {delay: 4}
      - {travel: [dump, pit]}
activities:
  - {id: prep, duration: 100}
  - {id: haul, after: [prep], work: {fleet: trucks, cycles: 1000}}
  - {id: cleanup, after: [haul], duration: 10}
run: {seed: 1, replications: 1, horizon: 1110}
expect:
  finished: false
  fleets.trucks.cycles: 49
  activities.prep.finish: 100
