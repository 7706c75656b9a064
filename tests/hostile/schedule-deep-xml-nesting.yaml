# attack: a schedule whose elements nest 200 000 levels deep (a recursive reader overflows its stack)
# setup: grep -v '^#' {file} > {work}/s.yaml
# setup: python3 -c 'import sys; n = 200000; sys.stdout.write("<Project>" + "<Tasks>" * n + "</Tasks>" * n + "</Project>\n")' > {work}/plan.xml
# args: validate {work}/s.yaml
# exit: 2
# message: plan.xml: line 1
# message: elements nested more than 256 levels deep
# memory: 512
sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 60], [0, 60]]
schedule: {import: plan.xml, format: mspdi}
