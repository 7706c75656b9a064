sitesim: 2
name: Haul road with crew crossings (fleet size trade-off)
description: >
  One loader fills dump trucks at the pit; the trucks haul 60 loads along a
  fenced haul road to the dump and come back empty. Two crews (material
  supply, formwork) pick their own way across the road through gaps in the
  fence and wait for trucks where that is quicker; a survey crew crosses on a
  fixed staking line and a drainage crew walks the ditch beside the road: they
  keep to their lines, so they can only wait for a gap between trucks, and
  when trucks come too close together for their walk they cannot avoid them
  and are exposed. Each
  crew goes each way every 4 minutes during the first 40 minutes of the dig,
  the same 40 minutes for every fleet size, so the figures compare like with
  like. More trucks finish the dig sooner, but only until the loader is busy
  all the time (about 6 trucks): after that extra trucks just queue at the
  pit. Meanwhile every extra truck adds truck passes per hour at the
  crossings and the ditch, so each walk is more likely to meet a truck: the
  crews wait longer at the gaps and spend more time inside a truck's safety
  zone. Sweep fleets.trucks.count over 1..8 to see the job get shorter while
  the crossings get more dangerous.
units: {length: m}

site:
  boundary: [[0, 0], [400, 0], [400, 160], [0, 160]]
  points:
    pit: [25, 80]
    dump: [375, 80]
    office-door: [120, 30]
    storage-door: [120, 130]
    rebar-yard: [260, 30]
    formwork-front: [260, 130]
    survey-south: [200, 45]
    survey-north: [200, 115]
    ditch-west: [290, 77]
    ditch-east: [330, 77]
  obstacles:
    # The haul road runs along y = 80 between two fences with three gaps
    # (x 114..126, 194..206 and 254..266) where the crews cross.
    - id: south-fence-west
      rect: {min: [45, 70], max: [114, 71]}
    - id: south-fence-mid-west
      rect: {min: [126, 70], max: [194, 71]}
    - id: south-fence-mid-east
      rect: {min: [206, 70], max: [254, 71]}
    - id: south-fence-east
      rect: {min: [266, 70], max: [355, 71]}
    - id: north-fence-west
      rect: {min: [45, 89], max: [114, 90]}
    - id: north-fence-mid-west
      rect: {min: [126, 89], max: [194, 90]}
    - id: north-fence-mid-east
      rect: {min: [206, 89], max: [254, 90]}
    - id: north-fence-east
      rect: {min: [266, 89], max: [355, 90]}
    - id: site-office
      rect: {min: [100, 10], max: [140, 25]}
    - id: material-storage
      rect: {min: [100, 135], max: [140, 150]}

resources:
  loader: {capacity: 1}

fleets:
  - id: trucks
    count: 4
    radius: 2.5
    speed: 4.0
    start_at: pit
    cycle:
      - use: loader
        duration: {exponential: {mean: 45}}
      - travel: [pit, dump]
      - delay: {triangular: {min: 40, mode: 60, max: 90}}
      - travel: [dump, pit]

workers:
  - id: material-supply
    radius: 0.5
    speed: 1.2
    trips:
      - {from: office-door, to: storage-door, every: 4min, start: 0, until: 40min}
      - {from: storage-door, to: office-door, every: 4min, start: 2min, until: 40min}
  - id: formwork
    radius: 0.5
    speed: 1.2
    trips:
      - {from: rebar-yard, to: formwork-front, every: 4min, start: 1min, until: 40min}
      - {from: formwork-front, to: rebar-yard, every: 4min, start: 3min, until: 40min}
  - id: survey
    radius: 0.5
    speed: 1.0
    trips:
      # The survey crew stakes out the road on a fixed line: it may wait for
      # a gap between trucks but not go round, so dense traffic exposes it.
      - {path: [survey-south, survey-north], every: 4min, start: 30s, until: 40min}
      - {path: [survey-north, survey-south], every: 4min, start: 150s, until: 40min}
  - id: drainage
    radius: 0.5
    speed: 1.0
    trips:
      # The drainage crew works beside the road: its line along the ditch is
      # 3 m from the trucks' track, inside their safety zone, so it can only
      # walk it between two truck passes; when passes come too close together
      # for its 40 s walk, it cannot avoid them and is exposed.
      - {path: [ditch-west, ditch-east], every: 4min, start: 90s, until: 40min}
      - {path: [ditch-east, ditch-west], every: 4min, start: 210s, until: 40min}

activities:
  - id: excavate
    work: {fleet: trucks, cycles: 60}

planning:
  sample_spacing: 2.0
  margin: 0.5
  velocity: exact
  safety_buffer: 1.0

run:
  seed: 42
  replications: 1
  horizon: 2d

# The trade-off itself, checked by `sitesim check scenarios/flagship.yaml`:
# a change that makes extra trucks stop shortening the job, or stop making
# the crossings more dangerous, fails here.
expect:
  sweep:
    set: fleets.trucks.count=1..8
    replications: 10
    trends:
      # Truck-bound up to about 5 trucks: every truck shortens the job.
      - {metric: makespan, trend: decreasing, over: [1, 5]}
      - {metric: makespan, trend: decreasing, spearman: 0.9}
      # More truck passes per hour at the crossings.
      - {metric: conflicts.naive, trend: increasing, spearman: 0.8}
      - {metric: conflicts.exposure, trend: increasing, spearman: 0.8}
      - {metric: trips.mean_wait, trend: increasing, spearman: 0.8}
