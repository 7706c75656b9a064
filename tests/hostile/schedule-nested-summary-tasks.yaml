# attack: 999 nested summary tasks over 99 000 tasks, each named by a link: holding every summary's tasks would take 800 MB
# setup: grep -v '^#' {file} > {work}/s.yaml
# setup: python3 -c 'import sys; t = lambda u, l, s, x="": "<Task><UID>%d</UID><OutlineLevel>%d</OutlineLevel><Summary>%d</Summary><Duration>PT1H0M0S</Duration>%s</Task>\n" % (u, l, s, x); sys.stdout.write("<Project><Tasks>" + "".join(t(i, i, 1) for i in range(1, 1000)) + "".join(t(1000 + i, 1000, 0) for i in range(99000)) + t(999999, 1, 0, "".join("<PredecessorLink><PredecessorUID>%d</PredecessorUID></PredecessorLink>" % i for i in range(1, 1000))) + "</Tasks></Project>\n")' > {work}/plan.xml
# args: validate {work}/s.yaml
# exit: 2
# message: plan.xml: the summary tasks the links name stand for more than 1000000 tasks in all
# memory: 512
sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 60], [0, 60]]
schedule: {import: plan.xml, format: mspdi}
