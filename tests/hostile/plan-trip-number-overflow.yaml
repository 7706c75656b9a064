# attack: plan selectors beyond any integer or any trip: usage errors naming the range, never a wrap-around
# args: plan {file} --trip 99999999999999999999999 --json {out}/p.json
# exit: 2
# args: plan {file} --trip 1 --json {out}/p.json
# exit: 2
# message: has 1 trip(s) (0..0)
# args: plan {file} --replication 2147483648 --json {out}/p.json
# exit: 2
# args: plan {file} --worker w --nth 18446744073709551616 --json {out}/p.json
# exit: 2
# args: plan {file} --trip=-1 --json {out}/p.json
# exit: 2
sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
workers:
  - id: w
    radius: 0.5
    speed: 1
    trips:
      - {path: [[10, 10], [10, 90]], depart: 5}
run: {horizon: 1h}
