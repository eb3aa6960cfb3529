"""compareGrainTimes.py same|sameState|largest <setDirA> <setDirB>: two ascii grain sets of one case, by id.
same:      exit 0 if every field of B is A's reordered by id, line for line (bit for bit).
sameState: the same for the grains' state, without verletOrigin (where the neighbour list was
           last built: a run across processes builds it anew when it restarts).
largest:   print the largest difference of a grain's position coordinate (1 if the ids differ)."""
import os
import re
import sys


def body(path):
    """The list of a native field file: what lies between its count's '(' and the last ')'."""
    text = open(path).read()
    start = text.index('\n(', text.index('* //')) + 2
    return text[start:text.rindex(')')]


def ids(d):
    return [int(x) for x in body(os.path.join(d, 'id')).split()]


STATE = ('position', 'U', 'omega', 'd', 'mass', 'force', 'torque')


def same(a, b, fields=STATE + ('verletOrigin',)):
    order = sorted(range(len(ids(a))), key=lambda i: ids(a)[i])
    for f in fields:
        la = [line for line in body(os.path.join(a, f)).split('\n') if line.strip()]
        lb = [line for line in body(os.path.join(b, f)).split('\n') if line.strip()]
        if len(la) != len(order) or [la[i] for i in order] != lb:
            sys.exit(f + ' differs')


def positions(d):
    xs = re.findall(r'\(([^()]*)\)', body(os.path.join(d, 'position')))
    return dict(zip(ids(d), ([float(v) for v in x.split()] for x in xs)))


def largest(a, b):
    pa, pb = positions(a), positions(b)
    print(max(abs(x - y) for i in pa for x, y in zip(pa[i], pb[i])) if pa.keys() == pb.keys() else 1)


{'same': same, 'sameState': lambda a, b: same(a, b, STATE), 'largest': largest}[sys.argv[1]](sys.argv[2], sys.argv[3])
