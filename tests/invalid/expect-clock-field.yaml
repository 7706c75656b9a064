sitesim: 2
site: {boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]}
calendar: {start: 2026-03-02 07:00, hours: {mon: 07:00-16:00}}
activities:
  - {id: pour, duration: 4h}
expect:
  makespan.finish_clock: {min: 0}
  activities.pour.start_clock: 0
# expect: 7:3: error: expect.makespan.finish_clock: 'makespan.finish_clock' is a wall-clock time (text, local site time), not a figure: expect 'makespan' (seconds from the project start) instead
# expect: 8:3: error: expect.activities.pour.start_clock: 'activities.pour.start_clock' is a wall-clock time (text, local site time), not a figure: expect 'activities.pour.start' (seconds from the project start) instead
