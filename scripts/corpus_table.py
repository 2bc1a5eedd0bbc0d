#!/usr/bin/env python3
"""Prints the main job's table from a compare report's results.json.

Usage: corpus_table.py REPORT_DIR/results.json
Columns: trace, frames (matched/total), pixels failing the policy per buffer
(colour/depth/stencil, summed over frames), seconds.
"""
import json
import os
import sys


def main():
    with open(sys.argv[1]) as f:
        results = json.load(f)
    rows = [('trace', 'frames', 'colour', 'depth', 'stencil', 'time')]
    for t in results['traces']:
        fail = {'color': 0, 'depth': 0, 'stencil': 0}
        for fr in t['frames']:
            for k in fail:
                fail[k] += fr['buffers'][k]['failing']
        name = os.path.basename(t['path'])
        if name.endswith('.gltape'):
            name = name[:-7]
        frames = '%d/%d' % (t['frames_matched'], t['frames_total'])
        if t['error']:
            frames += ' (error)'
        rows.append((name, frames, str(fail['color']), str(fail['depth']), str(fail['stencil']),
                     '%.1f s' % t['seconds']))
    widths = [max(len(r[i]) for r in rows) for i in range(len(rows[0]))]
    for i, r in enumerate(rows):
        print('  '.join(c.ljust(w) if j == 0 else c.rjust(w) for j, (c, w) in enumerate(zip(r, widths))))
        if i == 0:
            print('  '.join('-' * w for w in widths))
    print('frames: %d matched, %d differed (policy %s; colour/depth/stencil: pixels failing it)'
          % (results['frames_matched'], results['frames_differed'], results['policy']))


if __name__ == '__main__':
    main()
