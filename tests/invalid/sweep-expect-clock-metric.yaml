sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
calendar: {start: 2026-03-02 07:00, hours: {mon: 07:00-16:00, tue: 07:00-16:00}}
activities:
  - {id: a, duration: 1h}
expect:
  sweep:
    set: activities.a.duration=1h,2h
    trends:
      - {metric: activities.a.finish_clock, trend: increasing}
# expect: 11:18: error: expect.sweep.trends[0].metric: 'activities.a.finish_clock' is a wall-clock time (text, local site time), not a figure: expect 'activities.a.finish' (seconds from the project start) instead
