# attack: a P6 export of 100 000 activities in a chain: a lookup per activity among the project's 200 000 children would be quadratic
# setup: grep -v '^#' {file} > {work}/s.yaml
# setup: python3 -c 'import sys; n = 100000; sys.stdout.write("<APIBusinessObjects><Project><ObjectId>1</ObjectId>\n" + "".join("<Activity><ObjectId>%d</ObjectId><Id>A%d</Id><PlannedDuration>1.5</PlannedDuration></Activity>\n" % (i, i) for i in range(1, n + 1)) + "".join("<Relationship><ObjectId>%d</ObjectId><PredecessorActivityObjectId>%d</PredecessorActivityObjectId><SuccessorActivityObjectId>%d</SuccessorActivityObjectId><Type>Finish to Start</Type><Lag>1</Lag></Relationship>\n" % (i, i, i + 1) for i in range(1, n)) + "</Project></APIBusinessObjects>\n")' > {work}/plan.xml
# args: validate {work}/s.yaml
# exit: 0
# message: ok (0 obstacles, 0 equipment, 0 fleets, 0 workers, 100000 activities)
# timeout: 120
sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 60], [0, 60]]
schedule: {import: plan.xml, format: p6}
run: {horizon: 100000d}
