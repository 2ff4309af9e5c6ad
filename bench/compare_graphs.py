#!/usr/bin/env python3
# Are two graph JSON files the same graph? States (cf, pose, seed, graph, dof) and arcs (from, to,
# motion, poses) compared exactly, in order; prints the first difference. Usage: compare_graphs.py A.json B.json
import json,sys
a=json.load(open(sys.argv[1]));b=json.load(open(sys.argv[2]))
sa=[(s['cf'],s['pose'],s['seed'],s['graph'],s['dof']) for s in a['states']]
sb=[(s['cf'],s['pose'],s['seed'],s['graph'],s['dof']) for s in b['states']]
aa=[(x['from'],x['to'],x['motion'],x['poses']) for x in a['arcs']]
ab=[(x['from'],x['to'],x['motion'],x['poses']) for x in b['arcs']]
print('states',len(sa),len(sb),'same' if sa==sb else 'DIFFER','arcs',len(aa),len(ab),'same' if aa==ab else 'DIFFER')
if sa!=sb:
  for i,(x,y) in enumerate(zip(sa,sb)):
    if x!=y: print('first state diff',i,x[0],y[0]); break
if aa!=ab:
  for i,(x,y) in enumerate(zip(aa,ab)):
    if x!=y: print('first arc diff',i,x[:3],y[:3]); break
sys.exit(0 if sa == sb and aa == ab else 1)
