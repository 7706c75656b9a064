# Writes the scenario of route-points-among-many-obstacles.yaml: a 140 x 140
# grid of 4 x 4 obstacles on a 10-unit pitch and a 10,000-point route that
# weaves along the free rows between them.
BEGIN {
  print "sitesim: 1"
  print "site:"
  print "  boundary: [[0, 0], [1410, 0], [1410, 1410], [0, 1410]]"
  print "  obstacles:"
  k = 0
  for (i = 0; i < 140; i++)
    for (j = 0; j < 140; j++) {
      x = 10 + i * 10; y = 10 + j * 10
      printf "    - {id: o%d, rect: {min: [%d, %d], max: [%d, %d]}}\n", k++, x, y, x + 4, y + 4
    }
  printf "equipment:\n  - {id: t, radius: 0.5, speed: 2, pattern: once, route: ["
  for (n = 0; n < 10000; n++) {
    row = int(n / 140); col = n % 140
    x = (row % 2 == 0) ? 7 + col * 10 : 7 + (139 - col) * 10
    printf "%s[%d, %d]", (n ? ", " : ""), x, 7 + row * 10
  }
  print "]}"
  print "planning: {sample_spacing: 50}"
}
