# attack: 100 001 tasks in an MSPDI file: each would be an activity with its own events and records
# setup: grep -v '^#' {file} > {work}/s.yaml
# setup: python3 -c 'import sys; sys.stdout.write("<Project><Tasks>" + "".join("<Task><UID>%d</UID><Duration>PT1H0M0S</Duration></Task>\n" % i for i in range(1, 100002)) + "</Tasks></Project>\n")' > {work}/plan.xml
# args: validate {work}/s.yaml
# exit: 2
# message: plan.xml: the file holds 100001 tasks; the limit is 100000
sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 60], [0, 60]]
schedule: {import: plan.xml, format: mspdi}
