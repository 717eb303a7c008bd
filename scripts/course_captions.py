#!/usr/bin/env python3
"""Caption track (SRT) of the gait and backbone mode of a `--gait auto` run, from its series.csv.

usage: course_captions.py SERIES_CSV OUT.srt
then: ffmpeg -i VIDEO -i OUT.srt -map 0:v -map 1 -c:v copy -c:s mov_text VIDEO_WITH_CAPTIONS
"""
import csv
import sys
# caption track: the gait and backbone mode of an auto run, from its series.csv
rows = list(csv.DictReader(open(sys.argv[1])))
G = {0: 'wave', 1: 'tetrapod', 2: 'caterpillar', 3: 'tripod'}; M = {0: 'none', 1: 'gap', 2: 'climb'}
def ts(t):
    ms = int(round(t * 1000)); h, ms = divmod(ms, 3600000); m, ms = divmod(ms, 60000); s, ms = divmod(ms, 1000)
    return '%02d:%02d:%02d,%03d' % (h, m, s, ms)
segs, cur, start = [], None, float(rows[0]['time_s'])
for r in rows:
    k = (int(float(r['gait'])), int(float(r['backbone_mode'])))
    if k != cur:
        if cur is not None: segs.append((start, float(r['time_s']), cur))
        cur, start = k, float(r['time_s'])
segs.append((start, float(rows[-1]['time_s']), cur))
with open(sys.argv[2], 'w') as f:
    for i, (a, b, (g, m)) in enumerate(segs, 1):
        f.write('%d\n%s --> %s\nauto: gait %s, backbone %s\n\n' % (i, ts(a), ts(b), G[g], M[m]))
