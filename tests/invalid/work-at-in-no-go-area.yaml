sitesim: 2
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  obstacles:
    - {id: haul-road, rect: {min: [0, 40], max: [100, 50]}, for: workers}
workers:
  - {id: flagger, radius: 0.5, speed: 1, work_at: {point: [50, 45]}}
# expect: 7:59: error: workers[0].work_at.point: point lies inside obstacle 'haul-road'
