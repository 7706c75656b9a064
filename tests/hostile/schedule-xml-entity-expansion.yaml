# attack: a billion-laughs schedule: ten levels of entities expand 60 bytes into 60 GB
# args: validate {file}
# args: run {file} -o {out} --quiet
# exit: 2
# message: a document type declaration (<!DOCTYPE ...>) is not accepted
# memory: 512
sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 60], [0, 60]]
schedule: {import: schedule/entity-expansion.xml, format: mspdi}
