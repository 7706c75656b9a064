sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 60], [0, 60]]
schedule: {import: schedule/entities.xml, format: mspdi}
# expect: 4:20: error: schedule.import: schedule/entities.xml: line 2: a document type declaration (<!DOCTYPE ...>) is not accepted (schedule exports have none)
