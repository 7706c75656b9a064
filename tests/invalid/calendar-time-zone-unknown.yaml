sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90]}
calendar:
  start: 2026-03-02 07:00
  time_zone: Europe/Berlinn
  hours: {mon: 07:00-16:00}
activities:
  - {id: a, duration: 8h}
# expect: 7:14: error: calendar.time_zone: unknown time zone 'Europe/Berlinn': give an IANA name of the system's tz database (/usr/share/zoneinfo), such as 'Europe/Berlin' or 'UTC'
