"""The side-by-side M/M/1 (docs/performance.md) written for SimPy 4.

A source process starts one customer process per arrival; a customer requests
the server, holds it for its service time and releases it. Run with SimPy 4 on
PYTHONPATH (bench/peers/README.md). Prints the CPU seconds of each of 5 runs,
the minimum and customers/s, and the end time as a check that every program
simulated the same thing (the arrival sequence is mm1_stream.h's).
"""
import math
import sys
import time

import simpy

SEED = 20240601
MEAN_INTERARRIVAL = 4.0 / 3.0
MEAN_SERVICE = 1.0
MASK = (1 << 64) - 1


def stream(customers, seed=SEED):
    state = seed
    out = []
    for _ in range(2 * customers):
        state = (state + 0x9E3779B97F4A7C15) & MASK
        z = state
        z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & MASK
        z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & MASK
        z ^= z >> 31
        out.append(((z >> 11) + 0.5) * 2.0 ** -53)
    inter = [-MEAN_INTERARRIVAL * math.log(u) for u in out[0::2]]
    service = [-MEAN_SERVICE * math.log(u) for u in out[1::2]]
    return inter, service


def customer(env, server, service):
    req = server.request()
    yield req
    yield env.timeout(service)
    server.release(req)


def source(env, server, inter, service):
    for a, s in zip(inter, service):
        yield env.timeout(a)
        env.process(customer(env, server, s))


def main():
    customers = int(sys.argv[1]) if len(sys.argv) > 1 else 200000
    inter, service = stream(customers)
    best = float('inf')
    for run in range(5):
        t0 = time.process_time()
        env = simpy.Environment()
        server = simpy.Resource(env, 1)
        env.process(source(env, server, inter, service))
        env.run()
        cpu = time.process_time() - t0
        best = min(best, cpu)
        print(f'simpy run {run + 1}: {cpu:.4f} s CPU, end time {env.now!r}')
    print(f'simpy min of 5: {best:.4f} s CPU, {customers / best:.0f} customers/s')


if __name__ == '__main__':
    main()
