#!/usr/bin/env python3
# The state tables of docs/RESULTS.md from a graph file: one row per node (its CF, DOF, arcs at it,
# distinct PCs), or with --summary the counts by PCs and by DOF (for graphs too big to list).
# Usage: graph_tables.py GRAPH.json [--summary]   (a .xz file is read as it is)
import collections, json, lzma, sys


def load(path):
    opener = lzma.open if path.endswith('.xz') else open
    with opener(path, 'rt') as f:
        return json.load(f)


def main():
    g = load(sys.argv[1])
    states, arcs = g['states'], g['arcs']
    degree = collections.Counter()
    for a in arcs:
        degree[a['from']] += 1
        degree[a['to']] += 1
    if '--summary' in sys.argv[2:]:
        nodes, cfs = collections.Counter(), collections.defaultdict(set)
        for s in states:
            nodes[len(s['pcs'])] += 1
            cfs[len(s['pcs'])].add(s['cf'])
        print('| PCs | nodes | CFs |\n|---|---|---|')
        for k in sorted(nodes):
            print(f'| {k} | {nodes[k]:,} | {len(cfs[k]):,} |'.replace(',', ' '))
        dof = collections.Counter(s['dof'] for s in states)
        print('\n| DOF | ' + ' | '.join(str(d) for d in sorted(dof)) + ' |')
        print('|---|' + '---|' * len(dof))
        print('| nodes | ' + ' | '.join(str(dof[d]) for d in sorted(dof)) + ' |')
        return
    print('| node | CF | DOF | arcs | PCs |\n|---|---|---|---|---|')
    for s in states:
        node = f"{s['id']} (seed)" if s.get('seed') else str(s['id'])
        print(f"| {node} | `{s['cf']}` | {s['dof']} | {degree[s['id']]} | {len(s['pcs'])} |")


main()
