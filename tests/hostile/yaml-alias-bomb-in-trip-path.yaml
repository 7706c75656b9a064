# attack: an alias bomb (9^9 points) given as a worker's trip path and as named points, then swept
# args: validate {file}
# args: sweep {file} --set run.seed=1,2 -o {out} --quiet
# exit: 2
# message: site.points.A: expected a point [x, y], found a list of 9
# memory: 512
# timeout: 20
sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points:
    A: &a [[1, 1], [1, 1], [1, 1], [1, 1], [1, 1], [1, 1], [1, 1], [1, 1], [1, 1]]
    B: &b [*a, *a, *a, *a, *a, *a, *a, *a, *a]
    C: &c [*b, *b, *b, *b, *b, *b, *b, *b, *b]
    D: &d [*c, *c, *c, *c, *c, *c, *c, *c, *c]
    E: &e [*d, *d, *d, *d, *d, *d, *d, *d, *d]
    F: &f [*e, *e, *e, *e, *e, *e, *e, *e, *e]
    G: &g [*f, *f, *f, *f, *f, *f, *f, *f, *f]
    H: &h [*g, *g, *g, *g, *g, *g, *g, *g, *g]
    I: &i [*h, *h, *h, *h, *h, *h, *h, *h, *h]
workers:
  - id: w
    radius: 0.5
    speed: 1
    trips:
      - path: *i
        depart: 0
run: {seed: 1}
