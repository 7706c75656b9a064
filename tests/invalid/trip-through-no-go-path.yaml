sitesim: 2
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  obstacles:
    - {id: haul-road, rect: {min: [0, 40], max: [100, 50]}, for: workers}
equipment:
  - {id: truck, radius: 2, speed: 5, route: [[5, 45], [95, 45]]}
workers:
  - {id: w, radius: 0.5, speed: 1, trips: [{path: [[10, 10], [10, 90]]}]}
# expect: 9:51: error: workers[0].trips[0].path: leg 0 of the route crosses obstacle 'haul-road'
