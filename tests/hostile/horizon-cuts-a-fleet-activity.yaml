# attack: a horizon that cuts a fleet's work short must not pass the horizon off as the makespan nor report 0 utilisation
# args: run {file} -o {out} --no-report
# exit: 0
# message: warning: run.horizon (1110 s) cut the schedule short in 1 of 1 replication(s)
# message: makespan (finished only)
sitesim: 1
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
