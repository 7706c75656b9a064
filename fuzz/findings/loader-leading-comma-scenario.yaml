,Cs:
    - {id: hut, rect: {min: [40, 40], max: [60, 60]}}
resources: {loader: {capacity: 1}}
fleets:
  - id: trucks
    count: 2
    radius: 2
    speed: 5
    start_at: A
    cycle:
 