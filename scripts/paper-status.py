#!/usr/bin/env python3
"""Status of the paper-preset run: jobs done per figure and method, CPU spent, mean CPU per job by phi.

    scripts/paper-status.py [docs/figures/reproduce-paper/points]
"""
import json, glob, collections, sys
d = sys.argv[1] if len(sys.argv) > 1 else 'docs/figures/reproduce-paper/points'
done = collections.Counter(); cpu = collections.defaultdict(float); byphi = collections.defaultdict(list)
for f in glob.glob(d + '/*.json'):
    j = json.load(open(f)); m = j['job']['method']
    if m not in ('md', 'dsmc', 'dsmc-exact'):
        continue
    fig = j['job']['point']['figure']; done[(fig, m)] += 1
    c = j['rows'][0]['cpu_seconds'] if j['rows'] else 0.0
    cpu[(fig, m)] += c
    byphi[(m, fig, j['job']['point']['phi'])].append(c)
need = {('fig1','md'):1,('fig2','md'):1,('fig1','dsmc'):1,('fig2','dsmc'):1,('fig1','dsmc-exact'):1,('fig2','dsmc-exact'):1}
for fig, k in (('fig3', 7), ('fig4', 6), ('fig5', 3)):
    for m in ('md', 'dsmc', 'dsmc-exact'):
        need[(fig, m)] = k * 6
print('| figure | method | jobs done / all | CPU-s spent |')
print('|---|---|---:|---:|')
for key in sorted(need):
    print(f'| {key[0]} | {key[1]} | {done[key]} / {need[key]} | {cpu[key]:.0f} |')
print()
print('| method | figure | phi | jobs | mean CPU-s per job |')
print('|---|---|---|---:|---:|')
for k in sorted(byphi):
    v = byphi[k]; print(f'| {k[0]} | {k[1]} | {k[2]} | {len(v)} | {sum(v)/len(v):.0f} |')
print()
tot = sum(cpu.values()); print(f'total simulation CPU-s so far: {tot:.0f} ({tot/3600:.2f} CPU-h); jobs {sum(done.values())} of {sum(need.values())}')
