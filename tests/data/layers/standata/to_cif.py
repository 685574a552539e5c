#!/usr/bin/env python3
"""Writes each Standata material JSON in this folder as a P 1 CIF beside it (NAME.json -> NAME.cif): the
cell and the basis atoms' fractional coordinates unchanged, one atom-site row per basis atom.

Usage: python3 tests/data/layers/standata/to_cif.py
"""
import glob
import json
import os

HERE = os.path.dirname(os.path.abspath(__file__))

for path in sorted(glob.glob(os.path.join(HERE, '*.json'))):
    m = json.load(open(path))
    lat, basis = m['lattice'], m['basis']
    assert basis['units'] == 'crystal' and lat['units']['length'] == 'angstrom'
    elements = {e['id']: e['value'] for e in basis['elements']}
    stem = os.path.splitext(os.path.basename(path))[0]
    lines = ['# %s' % m['name'], '# converted by to_cif.py from %s (Standata, Apache-2.0)' % os.path.basename(path),
             '# %s, DOI %s' % (m['external']['url'], m['external']['doi']),
             'data_%s' % stem.replace('-', '_'), "_chemical_name_common '%s'" % m['name'].split(', ')[1]]
    for k in ('a', 'b', 'c'):
        lines.append('_cell_length_%s %r' % (k, lat[k]))
    for k in ('alpha', 'beta', 'gamma'):
        lines.append('_cell_angle_%s %r' % (k, lat[k]))
    lines += ["_space_group_name_H-M_alt 'P 1'", 'loop_', '_space_group_symop_operation_xyz', 'x,y,z', 'loop_',
              '_atom_site_label', '_atom_site_type_symbol', '_atom_site_fract_x', '_atom_site_fract_y',
              '_atom_site_fract_z']
    count = {}
    for c in basis['coordinates']:
        el = elements[c['id']]
        count[el] = count.get(el, 0) + 1
        lines.append('%s%d %s %r %r %r' % (el, count[el], el, *c['value']))
    open(os.path.join(HERE, stem + '.cif'), 'w').write('\n'.join(lines) + '\n')
