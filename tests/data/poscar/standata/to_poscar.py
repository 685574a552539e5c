#!/usr/bin/env python3
"""Writes three Standata monolayers of tests/data/layers/standata as VASP 5 POSCARs here, each in another of
the format's variants: graphene with Cartesian coordinates, MoS2 with Direct coordinates and a Selective
dynamics block, hBN with a negative scale factor (the cell's volume). The cell is the JSON's a, b, c, alpha,
beta, gamma with a along x and b in the xy plane; the atoms are the JSON's basis in its order.

Usage: python3 tests/data/poscar/standata/to_poscar.py
"""
import json
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))
LAYERS = os.path.join(HERE, '..', '..', 'layers', 'standata')


def lattice(l):
    al, be, ga = (math.radians(l[k]) for k in ('alpha', 'beta', 'gamma'))
    a = [l['a'], 0.0, 0.0]
    b = [l['b'] * math.cos(ga), l['b'] * math.sin(ga), 0.0]
    cx = l['c'] * math.cos(be)
    cy = l['c'] * (math.cos(al) - math.cos(be) * math.cos(ga)) / math.sin(ga)
    c = [cx, cy, math.sqrt(l['c'] ** 2 - cx ** 2 - cy ** 2)]
    return [a, b, c]


def det(m):
    return (m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
            m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]))


for stem, variant in (('graphene-2dm-3993', 'cartesian'), ('MoS2-2dm-3150', 'selective'),
                      ('hBN-2dm-4991', 'volume')):
    m = json.load(open(os.path.join(LAYERS, stem + '.json')))
    lat, basis = m['lattice'], m['basis']
    assert basis['units'] == 'crystal' and lat['units']['length'] == 'angstrom'
    L = lattice(lat)
    elements = {e['id']: e['value'] for e in basis['elements']}
    atoms = [(elements[c['id']], c['value']) for c in basis['coordinates']]
    species = []
    for el, _ in atoms:
        if not species or species[-1][0] != el:
            species.append([el, 0])
        species[-1][1] += 1
    lines = ['%s (Standata %s.json, Apache-2.0; written by to_poscar.py)' % (m['name'], stem),
             '%.10f' % (-det(L)) if variant == 'volume' else '1.0']
    lines += ['  %.10f %.10f %.10f' % tuple(v) for v in L]
    lines += ['  ' + ' '.join(el for el, _ in species), '  ' + ' '.join(str(n) for _, n in species)]
    if variant == 'selective':
        lines.append('Selective dynamics')
    lines.append('Cartesian' if variant == 'cartesian' else 'Direct')
    for el, f in atoms:
        if variant == 'cartesian':
            r = [sum(f[i] * L[i][j] for i in range(3)) for j in range(3)]
            lines.append('  %.10f %.10f %.10f' % tuple(r))
        elif variant == 'selective':
            lines.append('  %r %r %r T T F' % tuple(f))
        else:
            lines.append('  %r %r %r' % tuple(f))
    open(os.path.join(HERE, stem + '.poscar'), 'w').write('\n'.join(lines) + '\n')
