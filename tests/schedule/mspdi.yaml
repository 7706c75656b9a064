sitesim: 1
name: Haul road works
description: The schedule comes from MS Project (plan.mspdi.xml); mspdi-as-yaml.yaml writes it out.
units: {length: m}
site:
  boundary: [[0, 0], [120, 0], [120, 80], [0, 80]]
  points: {pit: [20, 60], dump: [100, 20], office: [60, 8], store: [60, 72]}
  obstacles:
    - {id: hut, rect: {min: [30, 5], max: [45, 20]}}
    - {id: spoil, rect: {min: [85, 55], max: [105, 70]}, initially: absent}
resources:
  loader: {capacity: 1}
fleets:
  - id: trucks
    count: 2
    radius: 2
    speed: 5
    start_at: pit
    cycle:
      - {use: loader, duration: 3min}
      - travel: [pit, dump]
      - {delay: 1min}
      - travel: [dump, pit]
workers:
  - {id: crew, radius: 0.5, speed: 1.2}
schedule:
  import: plan.mspdi.xml
  format: mspdi
  map:
    4:                                     # Excavation: done by the truck fleet
      work: {fleet: trucks, cycles: 6}
      layout: {add: [spoil]}
      on_finish: {remove: [spoil]}
    5:                                     # Foundations: the crew walks to the store
      trips:
        - {worker: crew, from: office, to: store, every: 4h}
run: {seed: 7, replications: 2, horizon: 3d}
