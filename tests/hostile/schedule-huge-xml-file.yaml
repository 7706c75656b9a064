# attack: a 65 MiB schedule file, beyond what any export of a site's schedule needs
# setup: grep -v '^#' {file} > {work}/s.yaml
# setup: truncate -s 65M {work}/plan.xml
# args: validate {work}/s.yaml
# exit: 2
# message: plan.xml: the file is too large (68157440 bytes; the limit is 64 MiB)
# memory: 512
sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 60], [0, 60]]
schedule: {import: plan.xml, format: p6}
