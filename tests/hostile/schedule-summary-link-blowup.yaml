# attack: one link between two summary tasks of 1001 tasks each stands for 1 002 001 precedences
# setup: grep -v '^#' {file} > {work}/s.yaml
# setup: python3 -c 'import sys; t = lambda u, l, s, x="": "<Task><UID>%d</UID><OutlineLevel>%d</OutlineLevel><Summary>%d</Summary><Duration>PT1H0M0S</Duration>%s</Task>\n" % (u, l, s, x); sys.stdout.write("<Project><Tasks>" + t(1, 1, 1) + "".join(t(10 + i, 2, 0) for i in range(1001)) + t(2, 1, 1, "<PredecessorLink><PredecessorUID>1</PredecessorUID></PredecessorLink>") + "".join(t(5000 + i, 2, 0) for i in range(1001)) + "</Tasks></Project>\n")' > {work}/plan.xml
# args: validate {work}/s.yaml
# exit: 2
# message: to more than 1000000 precedences
sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 60], [0, 60]]
schedule: {import: plan.xml, format: mspdi}
