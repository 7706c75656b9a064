# attack: billion laughs: 9 levels of anchors and aliases expand to 9^9 strings where the loader reads points, obstacles and ids
# args: validate {file}
# args: run {file} -o {out} --quiet
# exit: 2
# message: site.boundary[0]: expected a point [x, y], found a list of 9
# memory: 512
# timeout: 20
sitesim: 1
a: &a ["lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol"]
b: &b [*a, *a, *a, *a, *a, *a, *a, *a, *a]
c: &c [*b, *b, *b, *b, *b, *b, *b, *b, *b]
d: &d [*c, *c, *c, *c, *c, *c, *c, *c, *c]
e: &e [*d, *d, *d, *d, *d, *d, *d, *d, *d]
f: &f [*e, *e, *e, *e, *e, *e, *e, *e, *e]
g: &g [*f, *f, *f, *f, *f, *f, *f, *f, *f]
h: &h [*g, *g, *g, *g, *g, *g, *g, *g, *g]
i: &i [*h, *h, *h, *h, *h, *h, *h, *h, *h]
site:
  boundary: *i
  points: *i
  obstacles: [*i, *i]
description: *i
equipment: *i
workers: *i
activities: *i
expect: *i
