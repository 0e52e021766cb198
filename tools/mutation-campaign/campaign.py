#!/usr/bin/env python3
"""Mutation campaign for the inkrig command line (issue 17).

Takes seed files of the five input formats (BVH clips, outline JSON, SVG drawings, PNG/GIF
images, .inkrig projects), mutates them deterministically, runs every case through the
matching `inkrig` commands with a wall-time and an address-space cap, classifies each run and
checks every accepted output (glb through the Khronos validator, projects reloaded with
`inkrig info` and exported again, OBJ/STL parsed here). See README.md beside this file.

Exit status: 0 when no case crashed, timed out, ran out of memory or wrote an invalid output
(or left a file behind); 1 otherwise; 2 on bad usage.
"""

import argparse
import base64
import collections
import concurrent.futures
import copy
import json
import math
import os
import random
import re
import resource
import shlex
import shutil
import signal
import struct
import subprocess
import sys
import tempfile
import threading
import time
import zlib

FORMATS = ['bvh', 'outline', 'svg', 'image', 'project']

# Default share of the cases per format.
DEFAULT_SHARE = {'bvh': 0.24, 'outline': 0.20, 'svg': 0.18, 'image': 0.18,
                 'project': 0.20}

# Command kinds per format, with their weights.
COMMANDS = {
    'bvh': [('retarget-glb', 80), ('retarget-inkrig', 20)],
    'outline': [('mesh-glb', 35), ('rig-glb', 40), ('mesh-obj', 8), ('mesh-stl', 5),
                ('new-inkrig', 12)],
    'svg': [('mesh-glb', 40), ('rig-glb', 40), ('mesh-obj', 8), ('new-inkrig', 12)],
    'image': [('mesh-glb', 40), ('rig-glb', 40), ('mesh-obj', 8), ('new-inkrig', 12)],
    'project': [('info', 40), ('export-glb', 45), ('export-obj', 10),
                ('retarget-inkrig', 5)],
}

# Share of the random cases whose changes stay within every documented bound (so that most
# are accepted and their outputs checked).
EDGE_SHARE = {'bvh': 0.35, 'outline': 0.4, 'svg': 0.3, 'image': 0.3, 'project': 0.4}

INPUT_NAMES = {'bvh': 'clip.bvh', 'outline': 'sketch.json', 'svg': 'drawing.svg',
               'image': 'image.png', 'project': 'project.inkrig'}

# Numbers a careless or hostile file may hold, as text.
ABSURD_NUMBERS = [
    '1e308', '-1e308', '1e309', '-1e309', 'nan', 'NaN', '-nan', 'inf', '-inf', 'Infinity',
    '-Infinity', '1e-300', '-1e-300', '4.9e-324', '1e-320', '0', '-0', '1e200', '-1e200',
    '1.5e154', '1e7', '10000001', '-10000001', '99999999999999999999999999999',
    '18446744073709551616', '9223372036854775807', '-9223372036854775808', '2147483648',
    '-2147483649', '4294967296', '-1', '-100', '1e15', '0.001', '1e-7', '0x10', '1e', '-',
    '.', '1..2', '1e+', '+-1', '12345678901234567890.5', '']

# The same as JSON values (text that goes into the document as is).
ABSURD_JSON = [
    '1e308', '-1e308', '1e309', '-1e309', 'NaN', 'Infinity', '-Infinity', '1e-300',
    '-1e-300', '4.9e-324', '0', '-0', '1e200', '1.5e154', '1e7', '10000001', '1e15', '1e6',
    '99999999999999999999999999999', '18446744073709551616', '9223372036854775807',
    '-9223372036854775808', '2147483648', '-2147483649', '4294967296', '-1', '-100', '0.5',
    '1.0000000001', '1e-7']

WRONG_TYPES = ['"x"', '""', 'null', 'true', 'false', '[]', '{}', '[[]]', '{"a": 1}',
               '"1e308"', '[1e308]']

KB = 1024
GB = 1024 ** 3
MAX_MUTATED_BYTES = 24 * 1024 * KB
STOP_STACKING_BYTES = 2 * 1024 * KB


# ----------------------------------------------------------------------------------------
# Small helpers
# ----------------------------------------------------------------------------------------

def pick_weighted(rng, pairs):
    total = sum(weight for _, weight in pairs)
    point = rng.uniform(0, total)
    for value, weight in pairs:
        point -= weight
        if point <= 0:
            return value
    return pairs[-1][0]


def lines_of(data):
    return data.split(b'\n')


NUMBER_RE = re.compile(rb'(?<![A-Za-z_])[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?')


class Input:
    """The mutated bytes of one case and what was done to them."""

    def __init__(self, data, what, name=None):
        self.data = data
        self.what = what
        self.name = name


# ----------------------------------------------------------------------------------------
# Generic mutations (any format): bytes and lines
# ----------------------------------------------------------------------------------------

def m_flip_bits(rng, data):
    if not data:
        return data, 'flip (empty)'
    out = bytearray(data)
    n = rng.choice([1, 1, 1, 2, 3, 8])
    where = []
    for _ in range(n):
        i = rng.randrange(len(out))
        bit = rng.randrange(8)
        out[i] ^= 1 << bit
        where.append(f'{i}:{bit}')
    return bytes(out), 'flip bits ' + ','.join(where)


def m_set_bytes(rng, data):
    if not data:
        return data, 'set (empty)'
    out = bytearray(data)
    n = rng.choice([1, 1, 2, 4])
    where = []
    for _ in range(n):
        i = rng.randrange(len(out))
        value = rng.choice([0x00, 0xff, 0x7f, 0x80, 0x20, 0x0a, 0x0d, ord('{'), ord('}'),
                            ord('['), ord(']'), ord('"'), ord('<'), ord('>'), ord('-'),
                            ord('9'), ord('e'), ord('.')])
        out[i] = value
        where.append(f'{i}=0x{value:02x}')
    return bytes(out), 'set bytes ' + ','.join(where)


def m_truncate(rng, data):
    if len(data) < 2:
        return b'', 'truncate to 0'
    if rng.random() < 0.2:
        n = rng.randrange(0, min(32, len(data)))
    else:
        n = rng.randrange(1, len(data))
    return data[:n], f'truncate to {n} of {len(data)} bytes'


def m_delete_chunk(rng, data):
    if len(data) < 4:
        return data, 'delete chunk (too short)'
    a = rng.randrange(len(data))
    n = rng.randrange(1, max(2, min(len(data) - a, rng.choice([4, 64, 1024]))))
    return data[:a] + data[a + n:], f'delete {n} bytes at {a}'


def m_duplicate_chunk(rng, data):
    if len(data) < 4:
        return data + data, 'duplicate whole'
    a = rng.randrange(len(data))
    n = rng.randrange(1, max(2, min(len(data) - a, rng.choice([4, 64, 1024]))))
    times = rng.choice([1, 1, 2, 10, 100])
    return (data[:a + n] + data[a:a + n] * times + data[a + n:],
            f'duplicate {n} bytes at {a} x{times}')


def m_insert_random(rng, data):
    a = rng.randrange(len(data) + 1)
    n = rng.choice([1, 2, 8, 64])
    junk = bytes(rng.randrange(256) for _ in range(n))
    return data[:a] + junk + data[a:], f'insert {n} random bytes at {a}'


def m_duplicate_line(rng, data):
    lines = lines_of(data)
    i = rng.randrange(len(lines))
    times = rng.choice([1, 1, 2, 5, 100])
    lines[i:i + 1] = [lines[i]] * (times + 1)
    return b'\n'.join(lines), f'line {i + 1} repeated x{times}'


def m_delete_line(rng, data):
    lines = lines_of(data)
    if len(lines) < 2:
        return b'', 'delete only line'
    i = rng.randrange(len(lines))
    n = rng.choice([1, 1, 1, 2, 5])
    del lines[i:i + n]
    return b'\n'.join(lines), f'delete {n} line(s) from line {i + 1}'


def m_swap_lines(rng, data):
    lines = lines_of(data)
    if len(lines) < 2:
        return data, 'swap (one line)'
    i, j = rng.randrange(len(lines)), rng.randrange(len(lines))
    lines[i], lines[j] = lines[j], lines[i]
    return b'\n'.join(lines), f'swap lines {i + 1} and {j + 1}'


def m_absurd_numbers(rng, data):
    matches = list(NUMBER_RE.finditer(data))
    if not matches:
        return data, 'absurd numbers (none found)'
    n = rng.choice([1, 1, 1, 2, 3, 10])
    chosen = sorted(rng.sample(matches, min(n, len(matches))), key=lambda m: m.start())
    out = bytearray()
    last = 0
    what = []
    for m in chosen:
        token = rng.choice(ABSURD_NUMBERS)
        out += data[last:m.start()] + token.encode()
        last = m.end()
        what.append(f'@{m.start()}:{m.group().decode(errors="replace")}->{token!r}')
    out += data[last:]
    return bytes(out), 'numbers ' + ' '.join(what)


def m_encoding(rng, data):
    kind = rng.choice(['bom', 'crlf', 'cr', 'nul', 'badutf8', 'utf16', 'tabs'])
    if kind == 'bom':
        return b'\xef\xbb\xbf' + data, 'UTF-8 BOM in front'
    if kind == 'crlf':
        return data.replace(b'\n', b'\r\n'), 'CRLF line ends'
    if kind == 'cr':
        return data.replace(b'\n', b'\r'), 'lone CR line ends'
    if kind == 'tabs':
        return data.replace(b' ', b'\t'), 'tabs for spaces'
    a = rng.randrange(len(data) + 1)
    if kind == 'nul':
        return data[:a] + b'\x00' + data[a:], f'NUL at {a}'
    if kind == 'badutf8':
        return data[:a] + b'\xff\xfe\xc0\x80\xed\xa0\x80' + data[a:], f'bad UTF-8 at {a}'
    try:
        return data.decode('utf-8').encode('utf-16'), 'UTF-16 encoded'
    except UnicodeDecodeError:
        return data, 'UTF-16 (not text)'


BYTE_MUTATIONS = [(m_flip_bits, 4), (m_set_bytes, 3), (m_truncate, 3), (m_delete_chunk, 2),
                  (m_duplicate_chunk, 2), (m_insert_random, 1)]
TEXT_MUTATIONS = BYTE_MUTATIONS + [(m_duplicate_line, 3), (m_delete_line, 3),
                                   (m_swap_lines, 1), (m_absurd_numbers, 6), (m_encoding, 1)]


def generic_text(rng, data):
    return pick_weighted(rng, TEXT_MUTATIONS)(rng, data)


def generic_bytes(rng, data):
    return pick_weighted(rng, BYTE_MUTATIONS)(rng, data)


# ----------------------------------------------------------------------------------------
# JSON-level mutations (outline files and projects)
# ----------------------------------------------------------------------------------------

class Raw:
    """A JSON value written as this text (NaN, 1e309, big integers)."""

    def __init__(self, text):
        self.text = text


def dump_json(value):
    raws = {}

    def prepare(v):
        if isinstance(v, Raw):
            key = raws.setdefault(v.text, len(raws))
            return f'\u0001RAW{key}\u0001'
        if isinstance(v, dict):
            return {k: prepare(x) for k, x in v.items()}
        if isinstance(v, list):
            return [prepare(x) for x in v]
        return v

    text = json.dumps(prepare(value))
    if raws:
        by_key = {str(k): t for t, k in raws.items()}
        text = re.sub(r'"\\u0001RAW(\d+)\\u0001"', lambda m: by_key[m.group(1)], text)
    return text.encode()


def json_paths(value, path=(), out=None, limit=200000):
    if out is None:
        out = []
    if len(out) >= limit:
        return out
    out.append(path)
    if isinstance(value, dict):
        for k, v in value.items():
            json_paths(v, path + (k,), out, limit)
    elif isinstance(value, list):
        for i, v in enumerate(value):
            json_paths(v, path + (i,), out, limit)
    return out


def get_at(value, path):
    for p in path:
        value = value[p]
    return value


def set_at(value, path, new):
    if not path:
        return new
    parent = get_at(value, path[:-1])
    parent[path[-1]] = new
    return value


def path_text(path):
    text = ''
    for p in path:
        text += f'[{p}]' if isinstance(p, int) else f'.{p}'
    return text or '(root)'


def json_random_op(rng, doc):
    """One structural change at a random place of a parsed JSON document."""
    paths = json_paths(doc)
    # Half the time pick a top-level part first, so that a long list of points does not
    # take every mutation.
    tops = sorted({p[0] for p in paths if p}, key=str)
    if tops and rng.random() < 0.5:
        top = rng.choice(tops)
        paths = [p for p in paths if p and p[0] == top]
    path = rng.choice(paths)
    target = get_at(doc, path)
    ops = ['absurd', 'type', 'delete', 'duplicate', 'empty', 'extend', 'swap']
    op = rng.choice(ops)
    where = path_text(path)
    if op == 'absurd' or (op in ('extend', 'swap', 'empty') and
                          not isinstance(target, (list, dict))):
        token = rng.choice(ABSURD_JSON)
        return set_at(doc, path, Raw(token)), f'{where} = {token}'
    if op == 'type':
        token = rng.choice(WRONG_TYPES)
        return set_at(doc, path, Raw(token)), f'{where} = {token}'
    if op == 'delete':
        if not path:
            return Raw(rng.choice(WRONG_TYPES)), 'whole document replaced'
        parent = get_at(doc, path[:-1])
        del parent[path[-1]]
        return doc, f'delete {where}'
    if op == 'duplicate':
        if path and isinstance(path[-1], int):
            parent = get_at(doc, path[:-1])
            times = rng.choice([1, 2, 10, 1000])
            size = len(json.dumps(target, default=lambda raw: raw.text))
            times = max(1, min(times, (4 << 20) // max(1, size)))
            parent[path[-1]:path[-1]] = [copy.deepcopy(target) for _ in range(times)]
            return doc, f'{where} duplicated x{times}'
        token = rng.choice(ABSURD_JSON)
        return set_at(doc, path, Raw(token)), f'{where} = {token}'
    if op == 'empty':
        new = [] if isinstance(target, list) else {}
        return set_at(doc, path, new), f'{where} emptied'
    if op == 'extend':
        if isinstance(target, list) and target:
            times = rng.choice([2, 10, 1000])
            size = len(json.dumps(target[-1], default=lambda raw: raw.text))
            times = max(1, min(times, (4 << 20) // max(1, size)))
            target.extend([target[-1]] * times)
            return doc, f'{where} last element repeated x{times}'
        if isinstance(target, dict):
            target['unexpected'] = Raw(rng.choice(ABSURD_JSON + WRONG_TYPES))
            return doc, f'{where} gets an unexpected key'
        return doc, f'{where} unchanged'
    if op == 'swap':
        if isinstance(target, list) and len(target) > 1:
            i, j = rng.randrange(len(target)), rng.randrange(len(target))
            target[i], target[j] = target[j], target[i]
            return doc, f'{where} elements {i} and {j} swapped'
        if isinstance(target, list) and target:
            target.append(target[0])
            return doc, f'{where} first element appended'
        return doc, f'{where} unchanged'
    return doc, 'no-op'


def json_structural(rng, data, targeted=None):
    try:
        doc = json.loads(data)
    except ValueError:
        return generic_text(rng, data)
    what = []
    for _ in range(rng.choice([1, 1, 1, 2, 3]) if len(data) < 512 * KB else 1):
        if targeted and rng.random() < 0.6:
            result = targeted(rng, doc)
            if result is not None:
                doc, text = result
                what.append(text)
                continue
        doc, text = json_random_op(rng, doc)
        what.append(text)
    return dump_json(doc), '; '.join(what)


def deep_json(depth, kind, inner='[0, 0]'):
    if kind == 'array':
        return ('{"outlines": ' + '[' * depth + inner + ']' * depth + '}').encode()
    return ('{"outlines": [[[0,0],[1,0],[0,1]]], "x": ' + '{"a": ' * depth + '1' +
            '}' * depth + '}').encode()


# ----------------------------------------------------------------------------------------
# BVH
# ----------------------------------------------------------------------------------------

def bvh_split(data):
    i = data.find(b'MOTION')
    if i < 0:
        return data, b''
    return data[:i], data[i:]


def bvh_keep_frames(data, frames):
    """The clip with only its first `frames` rows (and a matching Frames: line)."""
    head, motion = bvh_split(data)
    lines = motion.replace(b'\r\n', b'\n').split(b'\n')
    out = []
    rows = 0
    for line in lines:
        stripped = line.strip()
        if stripped.startswith(b'Frames:'):
            out.append(b'Frames: %d' % frames)
        elif stripped.startswith(b'MOTION') or stripped.startswith(b'Frame Time'):
            out.append(line)
        elif stripped:
            if rows < frames:
                out.append(line)
                rows += 1
    return head.replace(b'\r\n', b'\n') + b'\n'.join(out) + b'\n'


def bvh_structural(rng, data):
    text = data
    head, motion = bvh_split(text)
    hlines = lines_of(head)
    mlines = lines_of(motion)
    kind = rng.choice(['frames', 'frametime', 'brace', 'extra-channels', 'channel-count',
                       'channel-name', 'offset', 'values', 'root-position', 'row-length',
                       'rows-repeat', 'no-motion', 'names', 'endsite-channels',
                       'motion-first', 'frames-missing'])

    def rebuild():
        return b'\n'.join(hlines) + b'\n'.join(mlines) if motion else b'\n'.join(hlines)

    if kind == 'frames':
        value = rng.choice(['999999999', '0', '-1', '1e308', 'nan', '18446744073709551616',
                            '1000001', '1000000', '', 'abc', '2.5', '4294967297'])
        for i, line in enumerate(mlines):
            if line.strip().startswith(b'Frames:'):
                mlines[i] = b'Frames: ' + value.encode()
        return rebuild(), f'Frames: {value}'
    if kind == 'frames-missing':
        mlines = [x for x in mlines if not x.strip().startswith(b'Frames:')]
        return rebuild(), 'no Frames: line'
    if kind == 'frametime':
        value = rng.choice(['0', '-0.0333', '1e308', '1e300', 'nan', 'inf', '1e-300',
                            '0.0009', '1.0001', '1', '0.001', '', '1e-7', '-1e308'])
        for i, line in enumerate(mlines):
            if line.strip().startswith(b'Frame Time'):
                mlines[i] = b'Frame Time: ' + value.encode()
        return rebuild(), f'Frame Time: {value}'
    if kind == 'brace':
        braces = [i for i, x in enumerate(hlines) if x.strip() in (b'{', b'}')]
        if braces:
            i = rng.choice(braces)
            what = hlines[i].strip().decode()
            if rng.random() < 0.7:
                del hlines[i]
                return rebuild(), f'removed "{what}" at line {i + 1}'
            hlines.insert(i, hlines[i])
            return rebuild(), f'doubled "{what}" at line {i + 1}'
    chans = [i for i, x in enumerate(hlines) if x.strip().startswith(b'CHANNELS')]
    if kind == 'extra-channels' and chans:
        i = rng.choice(chans)
        hlines.insert(i + 1, hlines[i])
        return rebuild(), f'CHANNELS line {i + 1} repeated'
    if kind == 'channel-count' and chans:
        i = rng.choice(chans)
        parts = hlines[i].split()
        count = int(parts[1]) if parts[1].isdigit() else 3
        new = rng.choice([0, count - 1, count + 1, 7, -1, 999999999, 2 ** 32 + count])
        parts[1] = str(new).encode()
        hlines[i] = b'\t' + b' '.join(parts)
        return rebuild(), f'CHANNELS count at line {i + 1}: {count} -> {new}'
    if kind == 'channel-name' and chans:
        i = rng.choice(chans)
        parts = hlines[i].split()
        if len(parts) > 2:
            j = rng.randrange(2, len(parts))
            new = rng.choice([b'Wrotation', parts[2], b'', b'Xposition', b'xrotation',
                              b'Xrotation' * 1000])
            old = parts[j]
            parts[j] = new
            hlines[i] = b'\t' + b' '.join(parts)
            return rebuild(), f'channel {old.decode()} at line {i + 1} -> {new[:20]!r}'
    if kind == 'offset':
        offs = [i for i, x in enumerate(hlines) if x.strip().startswith(b'OFFSET')]
        if offs:
            i = rng.choice(offs)
            parts = hlines[i].split()
            j = rng.randrange(1, len(parts))
            value = rng.choice(['1e200', '1.5e154', '1e7', '10000001', 'nan', '-1e308',
                                '1e-300', 'inf', '1e15'])
            parts[j] = value.encode()
            hlines[i] = b'\t' + b' '.join(parts)
            return rebuild(), f'OFFSET at line {i + 1} component {j} = {value}'
    rows = [i for i, x in enumerate(mlines)
            if x.strip() and not x.strip().startswith((b'MOTION', b'Frames', b'Frame Time'))]
    if kind == 'values' and rows:
        value = rng.choice(['1e308', '1e200', '1e7', '10000001', 'nan', '-1e308', '1e-300',
                            'inf', '1e15', '360000', '-360000'])
        n = rng.choice([1, 1, 3])
        what = []
        for _ in range(n):
            i = rng.choice(rows)
            parts = mlines[i].split()
            if parts:
                j = rng.randrange(len(parts))
                parts[j] = value.encode()
                mlines[i] = b' '.join(parts)
                what.append(f'row line {i} value {j}')
        return rebuild(), f'motion {value} at ' + ', '.join(what)
    if kind == 'root-position' and rows:
        value = rng.choice(['1e308', '1e300', '1e7', '-1e7', '9999999', '1e-300'])
        i = rows[0]
        parts = mlines[i].split()
        j = rng.randrange(min(3, len(parts)))
        parts[j] = value.encode()
        mlines[i] = b' '.join(parts)
        return rebuild(), f'first frame root position {j} = {value}'
    if kind == 'row-length' and rows:
        i = rng.choice(rows)
        parts = mlines[i].split()
        if rng.random() < 0.5 and parts:
            del parts[rng.randrange(len(parts))]
            what = 'one value fewer'
        else:
            parts.insert(rng.randrange(len(parts) + 1), b'0.0')
            what = 'one value more'
        mlines[i] = b' '.join(parts)
        return rebuild(), f'motion row line {i}: {what}'
    if kind == 'rows-repeat' and rows:
        times = rng.choice([10, 100, 1000])
        times = max(2, min(times, (8 << 20) // max(1, len(motion))))
        mlines = mlines[:rows[0]] + [mlines[r] for r in rows] * times
        return rebuild() + b'\n', f'motion rows repeated x{times} ({len(rows) * times} rows)'
    if kind == 'no-motion':
        return head, 'no MOTION section'
    if kind == 'motion-first' and motion:
        return motion + b'\n' + head, 'MOTION before HIERARCHY'
    if kind == 'names':
        joints = [i for i, x in enumerate(hlines)
                  if x.strip().startswith((b'JOINT', b'ROOT'))]
        if joints:
            i = rng.choice(joints)
            word = hlines[i].split()[0]
            other = rng.choice(joints)
            name = rng.choice([b'', b'X' * 100000, hlines[other].split(b' ', 1)[-1].strip()
                               if b' ' in hlines[other].strip() else b'Hips',
                               b'\xff\xfe', b'{', b'MOTION'])
            hlines[i] = b'\t' + word + (b' ' + name if name else b'')
            return rebuild(), f'joint at line {i + 1} named {name[:20]!r}'
    if kind == 'endsite-channels':
        ends = [i for i, x in enumerate(hlines) if x.strip().startswith(b'End Site')]
        if ends:
            i = rng.choice(ends)
            hlines.insert(i + 3, b'\tCHANNELS 3 Zrotation Yrotation Xrotation')
            return rebuild(), f'CHANNELS inside the End Site at line {i + 1}'
    return generic_text(rng, data)


def bvh_deep_chain(depth, channels=True):
    out = ['HIERARCHY', 'ROOT Hips', '{', 'OFFSET 0 0 0',
           'CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation']
    for i in range(depth):
        out.append(f'JOINT J{i}')
        out.append('{')
        out.append('OFFSET 0 1 0')
        out.append('CHANNELS 3 Zrotation Xrotation Yrotation' if channels else 'CHANNELS 0')
    out.append('End Site')
    out.append('{')
    out.append('OFFSET 0 1 0')
    out.append('}')
    out.extend(['}'] * (depth + 1))
    values = 6 + (3 * depth if channels else 0)
    out += ['MOTION', 'Frames: 2', 'Frame Time: 0.0333333']
    out.append(' '.join(['0'] * values))
    out.append(' '.join(['1'] * values))
    return ('\n'.join(out) + '\n').encode()


def bvh_wide(count):
    out = ['HIERARCHY', 'ROOT Hips', '{', 'OFFSET 0 0 0',
           'CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation']
    for i in range(count):
        angle = 2 * math.pi * i / count
        out += [f'JOINT J{i}', '{', f'OFFSET {10 * math.cos(angle):.4f} '
                f'{10 * math.sin(angle):.4f} 0', 'CHANNELS 3 Zrotation Xrotation Yrotation',
                'End Site', '{', 'OFFSET 0 5 0', '}', '}']
    out.append('}')
    values = 6 + 3 * count
    out += ['MOTION', 'Frames: 2', 'Frame Time: 0.0333333', ' '.join(['0'] * values),
            ' '.join(['5'] * values)]
    return ('\n'.join(out) + '\n').encode()


def bvh_rows(rows, frames_claim=None):
    head = ('HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\n'
            'CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n'
            'JOINT LeftUpLeg\n{\nOFFSET 9 -3 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n'
            'End Site\n{\nOFFSET 0 -42 0\n}\n}\n}\n')
    claim = rows if frames_claim is None else frames_claim
    motion = f'MOTION\nFrames: {claim}\nFrame Time: 0.001\n'.encode()
    return head.encode() + motion + b'0 90 0 0 0 0 0 0 0\n' * rows


def bvh_specials(walk):
    head, _ = bvh_split(walk)
    specials = [
        ('empty file [refuse]', b''),
        ('only HIERARCHY [refuse]', b'HIERARCHY\n'),
        ('whitespace only [refuse]', b' \n\t\r\n'),
        ('Frames: 999999999 with one row', bvh_keep_frames(walk, 1).replace(
            b'Frames: 1', b'Frames: 999999999')),
        ('Frames: 18446744073709551615', bvh_keep_frames(walk, 2).replace(
            b'Frames: 2', b'Frames: 18446744073709551615')),
        ('LeftUpLeg OFFSET 1e200 (issue 17 #1) [refuse]', walk.replace(
            b'OFFSET 9.0000 -3.0000 0.0000', b'OFFSET 1e200 -3.0000 0.0000', 1)),
        ('LeftUpLeg OFFSET 1.5e154 [refuse]', walk.replace(
            b'OFFSET 9.0000 -3.0000 0.0000', b'OFFSET 1.5e154 -3.0000 0.0000', 1)),
        ('LeftUpLeg OFFSET 9999999 (at the bound)', walk.replace(
            b'OFFSET 9.0000 -3.0000 0.0000', b'OFFSET 9999999 -3.0000 0.0000', 1)),
        ('all offsets 0', re.sub(rb'OFFSET [^\n]*', b'OFFSET 0 0 0', bvh_keep_frames(walk, 5))),
        ('Frame Time: 1e308 (issue 17 #2) [refuse]', walk.replace(
            b'Frame Time: 0.03333333333333333', b'Frame Time: 1e308')),
        ('Frame Time: 1 (at the bound)', bvh_keep_frames(walk, 10).replace(
            b'Frame Time: 0.03333333333333333', b'Frame Time: 1')),
        ('Frame Time: 0.001 (at the bound)', bvh_keep_frames(walk, 10).replace(
            b'Frame Time: 0.03333333333333333', b'Frame Time: 0.001')),
        ('deep JOINT chain 1000', bvh_deep_chain(1000)),
        ('deep JOINT chain 10000', bvh_deep_chain(10000)),
        ('deep JOINT chain 100000', bvh_deep_chain(100000)),
        ('deep JOINT chain 1000000 without channels', bvh_deep_chain(1000000, False)),
        ('10000 joints under the root', bvh_wide(10000)),
        ('1000 joints under the root', bvh_wide(1000)),
        ('100 joints under the root', bvh_wide(100)),
        ('500 001 rows (over the bound) [refuse]', bvh_rows(500001)),
        ('500 000 rows (at the bound)', bvh_rows(500000)),
        ('1 000 000 rows [refuse]', bvh_rows(1000000)),
        ('100 000 rows', bvh_rows(100000)),
        ('4 rows, Frames: 1000001', bvh_rows(4, 1000001)),
        ('header of walk, no rows', head + b'MOTION\nFrames: 0\nFrame Time: 0.0333\n'),
        ('unbalanced: 10000 { [refuse]', b'HIERARCHY\nROOT Hips\n' + b'{\n' * 10000),
        ('unbalanced: 10000 }', b'HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\nCHANNELS 0\n' +
         b'}\n' * 10000 + b'MOTION\nFrames: 1\nFrame Time: 0.03\n\n'),
        ('a 10 MB line', b'HIERARCHY\nROOT ' + b'A' * (10 * 1024 * 1024) + b'\n{\n}\n'),
        ('CRLF walk', bvh_keep_frames(walk, 10).replace(b'\n', b'\r\n')),
        ('lone-CR walk', bvh_keep_frames(walk, 10).replace(b'\n', b'\r')),
        ('no final newline, cut mid-row', bvh_keep_frames(walk, 10)[:-40]),
        ('two ROOTs', bvh_keep_frames(walk, 3).replace(b'MOTION', head.split(
            b'HIERARCHY', 1)[-1] + b'MOTION', 1)),
        ('binary junk after HIERARCHY [refuse]', b'HIERARCHY\n' + bytes(range(256)) * 64),
    ]
    return specials


# ----------------------------------------------------------------------------------------
# Outline JSON
# ----------------------------------------------------------------------------------------

def circle(n, r=50.0, cx=0.0, cy=0.0):
    return [[round(cx + r * math.cos(2 * math.pi * i / n), 6),
             round(cy + r * math.sin(2 * math.pi * i / n), 6)] for i in range(n)]


def outline_targeted(rng, doc):
    if not isinstance(doc, dict) or not isinstance(doc.get('outlines'), list):
        return None
    outlines = doc['outlines']
    kind = rng.choice(['version', 'scale', 'point-arity', 'pressure', 'hole', 'object-form',
                       'collapse', 'translate', 'many-copies', 'missing'])
    if kind == 'version':
        value = rng.choice(['2', '0', '-1', '1e308', '"1"', 'null', '1.5', '99999999999'])
        doc['version'] = Raw(value)
        return doc, f'version = {value}'
    if kind == 'missing':
        del doc['outlines']
        doc[rng.choice(['outline', 'Outlines', 'strokes'])] = outlines
        return doc, 'no "outlines" key (renamed)'
    if not outlines:
        return None
    i = rng.randrange(len(outlines))
    points = outlines[i].get('points') if isinstance(outlines[i], dict) else outlines[i]
    if not isinstance(points, list) or not points:
        return None
    if kind == 'scale':
        factor = rng.choice([1e-300, 1e-9, 1e5, 1e6, 1e7, 1.1e7, 1e300])
        for p in points:
            if isinstance(p, list):
                p[:] = [x * factor if isinstance(x, (int, float)) else x for x in p[:2]] + p[2:]
        return doc, f'outlines[{i}] scaled by {factor}'
    if kind == 'translate':
        offset = rng.choice([1e7, 9.9e6, -1e7, 1e15])
        for p in points:
            if isinstance(p, list) and p and isinstance(p[0], (int, float)):
                p[0] += offset
        return doc, f'outlines[{i}] moved by {offset}'
    if kind == 'point-arity':
        j = rng.randrange(len(points))
        new = rng.choice([[], [1], [1, 2, 3, 4], [1, 2, 2], [1, 2, -1], [1, 2, 1e308],
                          [[1, 2]], ['1', '2'], [None, None]])
        points[j] = new
        return doc, f'outlines[{i}][{j}] = {json.dumps(new)}'
    if kind == 'pressure':
        obj = {'points': [p[:2] if isinstance(p, list) else p for p in points]}
        value = rng.choice([[0.5], [0.5] * (len(points) + 1), [Raw('NaN')] * len(points),
                            [2.0] * len(points), 'full', None])
        obj['pressure'] = value
        outlines[i] = obj
        return doc, f'outlines[{i}].pressure = {str(value)[:40]}'
    if kind == 'hole':
        obj = {'points': points, 'hole': rng.choice([True, 'yes', 1, None])}
        outlines[i] = obj
        return doc, f'outlines[{i}].hole = {obj["hole"]!r}'
    if kind == 'object-form':
        obj = {'pointz': points} if rng.random() < 0.5 else {'points': None}
        outlines[i] = obj
        return doc, f'outlines[{i}] object without points'
    if kind == 'collapse':
        n = rng.choice([0, 1, 2, 3])
        outlines[i] = [points[0]] * n if rng.random() < 0.5 else points[:n]
        return doc, f'outlines[{i}] reduced to {n} points'
    if kind == 'many-copies':
        times = rng.choice([2, 100, 101, 1000, 10001])
        dx = rng.choice([0, 1000])
        step = max(1, len(points) * times // 300000)
        if step > 1:
            points = points[::step] if len(points[::step]) >= 3 else points[:3]
        copies = []
        for k in range(times):
            copies.append([[p[0] + dx * k, p[1]] if isinstance(p, list) and len(p) >= 2 and
                           all(isinstance(x, (int, float)) for x in p[:2]) else p
                           for p in points])
        doc['outlines'] = copies
        return doc, f'outlines[{i}] copied x{times} ({"disjoint" if dx else "on top"})'
    return None


def outline_specials():
    rng = random.Random(17)
    scribble = [[rng.uniform(0, 1000), rng.uniform(0, 1000)] for _ in range(100000)]
    comb = []
    for k in range(2000):
        comb += [[k * 2.0, 0.0], [k * 2.0 + 1.0, 1000.0]]
    comb += [[4000.0, -10.0], [0.0, -10.0]]
    tri = [[0, 0], [10, 0], [0, 10]]
    disjoint = [[[p[0] + 30 * (k % 40), p[1] + 30 * (k // 40)] for p in tri] for k in range(1001)]
    disjoint1000 = disjoint[:1000]
    return [
        ('empty object [refuse]', b'{}'),
        ('empty outlines [refuse]', b'{"outlines": []}'),
        ('empty file [refuse]', b''),
        ('null [refuse]', b'null'),
        ('array at top', b'[[[0,0],[1,0],[0,1]]]'),
        ('deep arrays 100000 [refuse]', deep_json(100000, 'array')),
        ('deep arrays 1000', deep_json(1000, 'array')),
        ('deep objects 100000 [refuse]', deep_json(100000, 'object')),
        ('scribble of 100000 random points (issue 17 #4) [refuse]',
         json.dumps({'outlines': [scribble]}).encode()),
        ('comb of 2000 long teeth', json.dumps({'outlines': [comb]}).encode()),
        ('1001 disjoint triangles [refuse]', json.dumps({'outlines': disjoint}).encode()),
        ('1000 disjoint triangles (at the bound)', json.dumps({'outlines': disjoint1000}).encode()),
        ('10001 triangles on top of each other [refuse]',
         json.dumps({'outlines': [tri] * 10001}).encode()),
        ('circle of 1000000 points (at the bound)',
         json.dumps({'outlines': [circle(1000000, 500.0)]}).encode()),
        ('circle of 1000001 points [refuse]',
         json.dumps({'outlines': [circle(1000001, 500.0)]}).encode()),
        ('circle of 200000 points, radius 1e7', json.dumps(
            {'outlines': [circle(200000, 9.9e6)]}).encode()),
        ('triangle with a 1e300 coordinate [refuse]',
         b'{"outlines": [[[0,0],[1e300,0],[0,10]]]}'),
        ('triangle with 1e309 (inf) coordinate [refuse]',
         b'{"outlines": [[[0,0],[1e309,0],[0,10]]]}'),
        ('NaN coordinates [refuse]', b'{"outlines": [[[NaN,0],[10,0],[0,10]]]}'),
        ('tiny triangle 1e-300', b'{"outlines": [[[0,0],[1e-300,0],[0,1e-300]]]}'),
        ('thin sliver 1e7 x 1e-7', b'{"outlines": [[[0,0],[1e7,0],[1e7,1e-7]]]}'),
        ('big triangle at the bound', b'{"outlines": [[[-1e7,-1e7],[1e7,-1e7],[0,1e7]]]}'),
        ('duplicate outlines key', b'{"outlines": [[[0,0],[10,0],[0,10]]], '
         b'"outlines": "x"}'),
        ('a 10 MB string', b'{"outlines": [], "name": "' + b'a' * (10 * 1024 * 1024) + b'"}'),
        ('unterminated string [refuse]', b'{"outlines": [[[0,0],[10,0],[0,10]]], "a": "abc'),
        ('all the same point x1000 [refuse]', json.dumps({'outlines': [[[5, 5]] * 1000]}).encode()),
        ('collinear 1000 points [refuse]', json.dumps(
            {'outlines': [[[k, 2 * k] for k in range(1000)]]}).encode()),
        ('figure eight [refuse]', b'{"outlines": [[[0,0],[10,10],[10,0],[0,10]]]}'),
        ('hole only', b'{"outlines": [{"points": [[0,0],[10,0],[0,10]], "hole": true}]}'),
        ('pressure 1e308', b'{"outlines": [[[0,0,1e308],[10,0,0.5],[0,10,0.5]]]}'),
        ('big integers', b'{"outlines": [[[0,0],[18446744073709551616,0],[0,10]]]}'),
        ('UTF-16 file', json.dumps({'outlines': [tri]}).encode('utf-16')),
        ('10000 nested rings', json.dumps({'outlines': [
            circle(16, 10.0 + k) for k in range(0, 10000)]}).encode()),
    ]


# ----------------------------------------------------------------------------------------
# SVG
# ----------------------------------------------------------------------------------------

SVG_HEAD = '<svg xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink"'


def svg_doc(body, attrs='viewBox="0 0 100 100"', prolog=''):
    return f'{prolog}{SVG_HEAD} {attrs}>{body}</svg>\n'.encode()


SVG_SEEDS = {
    'synthetic-circle.svg': svg_doc('<circle cx="50" cy="50" r="40"/>'),
    'synthetic-polygon.svg': svg_doc('<polygon points="10,10 90,20 60,90 20,70"/>'),
    'synthetic-donut.svg': svg_doc(
        '<path fill-rule="evenodd" d="M10 50 A40 40 0 1 0 90 50 A40 40 0 1 0 10 50 Z '
        'M35 50 A15 15 0 1 1 65 50 A15 15 0 1 1 35 50 Z"/>'),
    'synthetic-group.svg': svg_doc(
        '<defs><rect id="r" width="30" height="60"/></defs>'
        '<g transform="translate(10 20) rotate(10)"><use xlink:href="#r"/>'
        '<use href="#r" x="40"/><ellipse cx="30" cy="80" rx="25" ry="10"/></g>',
        'width="200" height="200" viewBox="0 0 120 120"'),
    'synthetic-styled.svg': svg_doc(
        '<style>.a{fill:#222;stroke:none}</style><rect x="0" y="0" width="100" height="100" '
        'fill="white"/><path class="a" d="M20,80 C20,20 80,20 80,80 Q50,60 20,80z"/>'),
}


def svg_numbers_path(count):
    rng = random.Random(count)
    parts = ['M50 50']
    for _ in range((count - 2) // 2):
        parts.append(f'L{rng.uniform(0, 100):.1f} {rng.uniform(0, 100):.1f}')
    return ' '.join(parts)


def svg_specials(png_seed, png_bomb):
    data_png = base64.b64encode(png_seed).decode()
    data_bomb = base64.b64encode(png_bomb).decode()
    laughs = '<!ENTITY lol "lol">' + ''.join(
        f'<!ENTITY lol{i} "{("&lol" + (str(i - 1) if i > 1 else "") + ";") * 10}">'
        for i in range(1, 10))
    uses = ''.join(
        f'<g id="u{i}"><use href="#u{i - 1}"/><use href="#u{i - 1}" x="1"/></g>'
        for i in range(1, 31))
    def deep_g(n):
        return svg_doc('<g>' * n + '<circle cx="50" cy="50" r="40"/>' + '</g>' * n)

    many = ''.join(f'<circle cx="{(k % 100) * 10 + 5}" cy="{(k // 100) * 10 + 5}" r="3"/>'
                   for k in range(10000))
    return [
        ('XXE file entity in an attribute', svg_doc(
            '<path d="&xxe;"/><circle cx="50" cy="50" r="40"/>',
            prolog='<?xml version="1.0"?><!DOCTYPE svg [<!ENTITY xxe SYSTEM '
                   '"file:///etc/passwd">]>')),
        ('XXE file entity in text', svg_doc(
            '<desc>&xxe;</desc><circle cx="50" cy="50" r="40"/>',
            prolog='<?xml version="1.0"?><!DOCTYPE svg [<!ENTITY xxe SYSTEM '
                   '"/etc/hostname">]>')),
        ('XXE parameter entity', svg_doc(
            '<circle cx="50" cy="50" r="40"/>',
            prolog='<?xml version="1.0"?><!DOCTYPE svg [<!ENTITY % p SYSTEM '
                   '"file:///etc/passwd"> %p;]>')),
        ('billion laughs in desc', svg_doc(
            '<desc>&lol9;</desc><circle cx="50" cy="50" r="40"/>',
            prolog=f'<?xml version="1.0"?><!DOCTYPE svg [{laughs}]>')),
        ('billion laughs in an attribute', svg_doc(
            '<circle class="&lol9;" cx="50" cy="50" r="40"/>',
            prolog=f'<?xml version="1.0"?><!DOCTYPE svg [{laughs}]>')),
        ('quadratic blowup: 50 KB entity x 5000', svg_doc(
            '<desc>' + '&big;' * 5000 + '</desc><circle cx="50" cy="50" r="40"/>',
            prolog='<?xml version="1.0"?><!DOCTYPE svg [<!ENTITY big "' + 'x' * 50000 +
                   '">]>')),
        ('<use> doubling 30 levels (2^30 circles)', svg_doc(
            '<defs><circle id="u0" cx="50" cy="50" r="40"/>' + uses + '</defs>'
            '<use href="#u30"/>')),
        ('<use> of itself', svg_doc('<g id="a"><circle cx="50" cy="50" r="40"/>'
                                    '<use href="#a"/></g>')),
        ('<use> cycle of two', svg_doc('<g id="a"><use href="#b"/></g><g id="b">'
                                       '<use href="#a"/><circle cx="50" cy="50" r="40"/></g>')),
        ('gradient inheriting from itself', svg_doc(
            '<defs><linearGradient id="g" xlink:href="#g"/></defs>'
            '<circle fill="url(#g)" cx="50" cy="50" r="40"/>')),
        ('clip-path referencing itself', svg_doc(
            '<defs><clipPath id="c" clip-path="url(#c)"><circle cx="50" cy="50" r="40"/>'
            '</clipPath></defs><rect clip-path="url(#c)" width="100" height="100"/>')),
        ('nested <g> 1000 deep', deep_g(1000)),
        ('nested <g> 100000 deep', deep_g(100000)),
        ('<image> of an absolute path', svg_doc(
            '<image x="0" y="0" width="100" height="100" xlink:href="/etc/passwd"/>'
            '<circle cx="50" cy="50" r="10"/>')),
        ('<image> of a file URL', svg_doc(
            '<image width="100" height="100" xlink:href="file:///proc/self/environ"/>'
            '<circle cx="50" cy="50" r="10"/>')),
        ('<image> of a relative PNG, href [refuse]', svg_doc(
            '<image width="100" height="100" href="image.png"/>')),
        ('<image> of a relative PNG [refuse]', svg_doc(
            '<image width="100" height="100" xlink:href="image.png"/>')),
        ('<image> data: PNG', svg_doc(
            f'<image width="100" height="100" xlink:href="data:image/png;base64,{data_png}"/>')),
        ('<image> data: PNG bomb 40000x40000', svg_doc(
            f'<image width="100" height="100" xlink:href="data:image/png;base64,{data_bomb}"/>')),
        ('<image> data: SVG of itself', svg_doc(
            '<image width="100" height="100" xlink:href="data:image/svg+xml;base64,' +
            base64.b64encode(svg_doc(
                '<image width="100" height="100" xlink:href="data:image/svg+xml;base64,' +
                base64.b64encode(svg_doc('<circle cx="50" cy="50" r="40"/>')).decode() +
                '"/>')).decode() + '"/>')),
        ('width and height 1e308, no viewBox', svg_doc(
            '<circle cx="50" cy="50" r="40"/>', 'width="1e308" height="1e308"')),
        ('width and height 100000000', svg_doc(
            '<circle cx="50" cy="50" r="40"/>', 'width="100000000" height="100000000"')),
        ('viewBox 1e308', svg_doc('<circle cx="50" cy="50" r="40"/>',
                                  'viewBox="0 0 1e308 1e308"')),
        ('viewBox 1e-300', svg_doc('<circle cx="5e-301" cy="5e-301" r="4e-301"/>',
                                   'viewBox="0 0 1e-300 1e-300"')),
        ('viewBox nan', svg_doc('<circle cx="50" cy="50" r="40"/>', 'viewBox="0 0 nan nan"')),
        ('viewBox negative', svg_doc('<circle cx="50" cy="50" r="40"/>',
                                     'viewBox="0 0 -100 -100"')),
        ('viewBox 1 x 1e7', svg_doc('<rect width="1" height="1e7"/>',
                                    'viewBox="0 0 1 10000000"')),
        ('path of 10000 numbers (at the bound)', svg_doc(
            f'<path d="{svg_numbers_path(10000)}"/>')),
        ('path of 10002 numbers [refuse]', svg_doc(f'<path d="{svg_numbers_path(10002)}"/>')),
        ('polyline of 39998 numbers, stroke 1e308', svg_doc(
            f'<path stroke="black" stroke-width="1e308" d="{svg_numbers_path(39998)}"/>')),
        ('arc of radius 1e308', svg_doc('<path d="M10 10 A1e308 1e308 0 1 1 90 90 Z"/>')),
        ('transform scale(1e308)', svg_doc('<g transform="scale(1e308)">'
                                           '<circle cx="50" cy="50" r="40"/></g>')),
        ('transform scale(1e-300)', svg_doc('<g transform="scale(1e-300)">'
                                            '<circle cx="50" cy="50" r="40"/></g>')),
        ('transform matrix of nan', svg_doc('<g transform="matrix(nan 0 0 nan 0 0)">'
                                            '<circle cx="50" cy="50" r="40"/></g>')),
        ('10000 transforms on one element', svg_doc(
            '<circle transform="' + 'rotate(1) ' * 10000 + '" cx="50" cy="50" r="40"/>')),
        ('10000 small circles', svg_doc(many, 'viewBox="0 0 1000 1000"')),
        ('text with font-size 1e308', svg_doc(
            '<text x="10" y="50" font-size="1e308">Hi</text><circle cx="50" cy="50" r="20"/>')),
        ('text of 100000 characters', svg_doc(
            '<text x="0" y="50" font-size="10">' + 'W' * 100000 + '</text>')),
        ('stylesheet import of a file', svg_doc(
            '<style>@import url(file:///etc/passwd);</style><circle cx="50" cy="50" r="40"/>')),
        ('xml-stylesheet of a file', svg_doc(
            '<circle cx="50" cy="50" r="40"/>',
            prolog='<?xml-stylesheet type="text/css" href="file:///etc/passwd"?>')),
        ('style of 100000 rules', svg_doc(
            '<style>' + ''.join(f'.c{k} circle{{fill:red}} ' for k in range(100000)) +
            '</style><circle cx="50" cy="50" r="40"/>')),
        ('pattern tile 1e-300', svg_doc(
            '<defs><pattern id="p" width="1e-300" height="1e-300" patternUnits="userSpaceOnUse">'
            '<rect width="1e-300" height="1e-300"/></pattern></defs>'
            '<circle fill="url(#p)" cx="50" cy="50" r="40"/>')),
        ('gzip header [refuse]', b'\x1f\x8b\x08\x00' + b'\x00' * 64),
        ('no svg element [refuse]', b'<?xml version="1.0"?><html><svg/></html>'),
        ('unclosed tags', b'<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 10 10">'
         b'<g><circle cx="5" cy="5" r="4">'),
        ('empty svg [refuse]', svg_doc('')),
        ('white square only [refuse]', svg_doc('<rect width="100" height="100" fill="white"/>')),
    ]


def svg_structural(rng, data):
    text = data.decode('utf-8', errors='replace')
    kind = rng.choice(['attr-number', 'viewbox', 'size', 'transform', 'nest', 'duplicate-el',
                       'remove-close', 'entity', 'image-link', 'd-garbage'])
    if kind == 'attr-number':
        return m_absurd_numbers(rng, data)
    if kind == 'viewbox':
        value = ' '.join(rng.choice(ABSURD_NUMBERS[:24] + ['0', '100']) for _ in range(4))
        if 'viewBox="' in text:
            text = re.sub(r'viewBox="[^"]*"', f'viewBox="{value}"', text, count=1)
        else:
            text = text.replace('<svg', f'<svg viewBox="{value}"', 1)
        return text.encode(), f'viewBox="{value}"'
    if kind == 'size':
        w = rng.choice(['1e308', '0', '-5', '100000000', '1e-300', 'nan', '100%', '2147483648'])
        h = rng.choice(['1e308', '0', '-5', '100000000', '1e-300', 'nan', '100%', '2147483648'])
        i = text.find('<svg')
        j = text.find('>', i)
        if i >= 0 and j > i:
            tag = re.sub(r'\s(width|height)="[^"]*"', '', text[i:j])
            text = text[:i] + tag.replace('<svg', f'<svg width="{w}" height="{h}"', 1) + \
                text[j:]
            return text.encode(), f'width="{w}" height="{h}"'
    if kind == 'transform':
        value = rng.choice(['scale(1e308)', 'scale(0)', 'scale(1e-300)', 'rotate(nan)',
                            'translate(1e308 1e308)', 'matrix(0 0 0 0 0 0)', 'skewX(90)',
                            'scale(-1e7)', 'matrix(1e308 1 1 1e308 0 0)'])
        tags = [m.start() for m in re.finditer(r'<(path|g|circle|rect|polygon|ellipse)\b', text)]
        if tags:
            at = rng.choice(tags)
            end = text.index(' ', at) if ' ' in text[at:at + 20] else at + 2
            text = text[:end] + f' transform="{value}"' + text[end:]
            return text.encode(), f'transform="{value}" at {at}'
    if kind == 'nest':
        depth = rng.choice([100, 1000, 10000])
        i = text.find('>', text.find('<svg'))
        if i > 0:
            text = text[:i + 1] + '<g>' * depth + text[i + 1:].replace(
                '</svg>', '</g>' * depth + '</svg>', 1)
            return text.encode(), f'everything inside {depth} nested <g>'
    if kind == 'duplicate-el':
        els = list(re.finditer(r'<(path|circle|rect|polygon|ellipse|use)\b[^>]*/>', text))
        if els:
            m = rng.choice(els)
            times = rng.choice([2, 100, 1000])
            text = text[:m.end()] + m.group() * times + text[m.end():]
            return text.encode(), f'element at {m.start()} repeated x{times}'
    if kind == 'remove-close':
        closes = [m.start() for m in re.finditer(r'</[a-z]+>|/>', text)]
        if closes:
            at = rng.choice(closes)
            end = text.index('>', at) + 1
            return (text[:at] + text[end:]).encode(), f'closing tag at {at} removed'
    if kind == 'entity':
        value = rng.choice(['&undefined;', '&#0;', '&#xFFFFFFFF;', '&amp', '&#x110000;'])
        tags = [m.end() for m in re.finditer(r'<(path|circle|rect|polygon|g)\b', text)]
        if tags:
            at = rng.choice(tags)
            text = text[:at] + f' id="{value}"' + text[at:]
            return text.encode(), f'attribute with {value} at {at}'
    if kind == 'image-link':
        href = rng.choice(['/etc/passwd', 'file:///etc/shadow', '../../../../etc/passwd',
                           'image.png', '/work/campaign/tests/studio/data/doll-front.png',
                           'data:image/png;base64,AAAA', 'data:,', 'data:image/png;base64,'])
        attr = rng.choice(['href', 'xlink:href'])
        text = text.replace('</svg>', f'<image width="50" height="50" {attr}="{href}"/></svg>')
        return text.encode(), f'<image href="{href}">'
    if kind == 'd-garbage':
        ds = list(re.finditer(r'\sd="([^"]*)"', text))
        if ds:
            m = rng.choice(ds)
            d = m.group(1)
            op = rng.choice(['cut', 'letters', 'arcflags', 'numbers'])
            if op == 'cut':
                d = d[:rng.randrange(len(d) + 1)]
            elif op == 'letters':
                i = rng.randrange(len(d) + 1)
                d = d[:i] + rng.choice(['X', 'Z Z Z', 'A', 'M', 'e', 'e999', '..']) + d[i:]
            elif op == 'arcflags':
                d = d + ' A 1e308 1e308 1e308 2 7 1e308 1e308'
            else:
                return m_absurd_numbers(rng, data)
            text = text[:m.start(1)] + d + text[m.end(1):]
            return text.encode(), f'path data {op} at {m.start(1)}'
    return generic_text(rng, data)


# ----------------------------------------------------------------------------------------
# Images: PNG and GIF writers, readers and mutations
# ----------------------------------------------------------------------------------------

def png_chunk(kind, data):
    return (struct.pack('>I', len(data)) + kind + data +
            struct.pack('>I', zlib.crc32(kind + data) & 0xffffffff))


def png_from_rows(width, height, rows_fn, color_type=0, bit_depth=8, extra=b''):
    """rows_fn(y) -> the filtered row bytes (filter byte included)."""
    ihdr = struct.pack('>IIBBBBB', width, height, bit_depth, color_type, 0, 0, 0)
    comp = zlib.compressobj(9)
    parts = [comp.compress(rows_fn(y)) for y in range(height)]
    parts.append(comp.flush())
    return (b'\x89PNG\r\n\x1a\n' + png_chunk(b'IHDR', ihdr) + extra +
            png_chunk(b'IDAT', b''.join(parts)) + png_chunk(b'IEND', b''))


def png_bomb(width, height, color_type=0, bit_depth=1):
    """A figure (a centred rectangle) on a plain ground, at a size far past what is sane."""
    channels = {0: 1, 2: 3, 3: 1, 4: 2, 6: 4}[color_type]
    row_bytes = (width * channels * bit_depth + 7) // 8
    ground = b'\x00' + b'\x00' * row_bytes
    quarter = row_bytes // 4
    figure = b'\x00' + b'\x00' * quarter + b'\xff' * (row_bytes - 2 * quarter) + \
        b'\x00' * quarter
    extra = png_chunk(b'PLTE', b'\x00\x00\x00\xff\xff\xff') if color_type == 3 else b''
    comp = zlib.compressobj(9)
    parts = []
    band = height // 4
    for row, count in ((ground, band), (figure, height - 2 * band), (ground, band)):
        per_block = max(1, (8 << 20) // len(row))
        while count > 0:
            n = min(count, per_block)
            parts.append(comp.compress(row * n))
            count -= n
    parts.append(comp.flush())
    ihdr = struct.pack('>IIBBBBB', width, height, bit_depth, color_type, 0, 0, 0)
    return (b'\x89PNG\r\n\x1a\n' + png_chunk(b'IHDR', ihdr) + extra +
            png_chunk(b'IDAT', b''.join(parts)) + png_chunk(b'IEND', b''))


def rasterize(outlines, size):
    """Even-odd scanline fill of outline polygons into a size x size boolean grid."""
    points = [p for o in outlines for p in o]
    xs = [p[0] for p in points]
    ys = [p[1] for p in points]
    x0, x1, y0, y1 = min(xs), max(xs), min(ys), max(ys)
    scale = (size * 0.8) / max(x1 - x0, y1 - y0, 1e-9)
    ox = (size - (x1 - x0) * scale) / 2
    oy = (size - (y1 - y0) * scale) / 2
    polys = [[(ox + (p[0] - x0) * scale, size - (oy + (p[1] - y0) * scale)) for p in o]
             for o in outlines]
    grid = [[False] * size for _ in range(size)]
    for y in range(size):
        yc = y + 0.5
        xs_cross = []
        for poly in polys:
            n = len(poly)
            for i in range(n):
                (ax, ay), (bx, by) = poly[i], poly[(i + 1) % n]
                if (ay <= yc < by) or (by <= yc < ay):
                    xs_cross.append(ax + (yc - ay) * (bx - ax) / (by - ay))
        xs_cross.sort()
        for a, b in zip(xs_cross[0::2], xs_cross[1::2]):
            for x in range(max(0, int(a + 0.5)), min(size, int(b + 0.5))):
                grid[y][x] = True
    return grid


def png_from_grid(grid, color_type):
    h = len(grid)
    w = len(grid[0])
    if color_type == 0:
        rows = [b'\x00' + bytes(0 if v else 255 for v in row) for row in grid]
        return png_from_rows(w, h, lambda y: rows[y], 0, 8)
    if color_type == 6:
        rows = [b'\x00' + b''.join(b'\x20\x40\x80\xff' if v else b'\x00\x00\x00\x00'
                                   for v in row) for row in grid]
        return png_from_rows(w, h, lambda y: rows[y], 6, 8)
    if color_type == 3:
        rows = [b'\x00' + bytes(1 if v else 0 for v in row) for row in grid]
        return png_from_rows(w, h, lambda y: rows[y], 3, 8,
                             png_chunk(b'PLTE', b'\xff\xff\xff\x10\x10\x10'))
    # 1-bit grayscale
    rows = []
    for row in grid:
        bits = bytearray((w + 7) // 8)
        for x, v in enumerate(row):
            if not v:
                bits[x // 8] |= 0x80 >> (x % 8)
        rows.append(b'\x00' + bytes(bits))
    return png_from_rows(w, h, lambda y: rows[y], 0, 1)


def lzw_encode(pixels, min_code_size):
    clear = 1 << min_code_size
    end = clear + 1
    out_bits = []

    class Bits:
        acc = 0
        n = 0
        data = bytearray()

    bits = Bits()

    def emit(code, size):
        bits.acc |= code << bits.n
        bits.n += size
        while bits.n >= 8:
            bits.data.append(bits.acc & 0xff)
            bits.acc >>= 8
            bits.n -= 8

    table = {bytes([i]): i for i in range(clear)}
    next_code = end + 1
    size = min_code_size + 1
    emit(clear, size)
    w = b''
    for p in pixels:
        c = bytes([p])
        wc = w + c
        if wc in table:
            w = wc
            continue
        emit(table[w], size)
        if next_code < 4096:
            table[wc] = next_code
            next_code += 1
            if next_code > (1 << size) and size < 12:
                size += 1
        else:
            emit(clear, size)
            table = {bytes([i]): i for i in range(clear)}
            next_code = end + 1
            size = min_code_size + 1
        w = c
    if w:
        emit(table[w], size)
    emit(end, size)
    if bits.n:
        bits.data.append(bits.acc & 0xff)
    del out_bits
    return bytes(bits.data)


def gif_from_grid(grid):
    h = len(grid)
    w = len(grid[0])
    pixels = bytes(1 if v else 0 for row in grid for v in row)
    data = lzw_encode(pixels, 2)
    blocks = b''.join(bytes([len(data[i:i + 255])]) + data[i:i + 255]
                      for i in range(0, len(data), 255)) + b'\x00'
    header = b'GIF89a' + struct.pack('<HHBBB', w, h, 0x81, 0, 0)
    palette = b'\xff\xff\xff\x00\x00\x00' + b'\x00' * 6
    desc = b'\x2c' + struct.pack('<HHHHB', 0, 0, w, h, 0)
    return header + palette + desc + b'\x02' + blocks + b'\x3b'


def png_with_size(data, width, height):
    chunks = png_chunks(data)
    ihdr = bytearray(chunks[0][1])
    ihdr[0:8] = struct.pack('>II', width, height)
    chunks[0][1] = bytes(ihdr)
    return png_join(chunks)


def png_chunks(data):
    chunks = []
    i = 8
    while i + 8 <= len(data):
        length = struct.unpack('>I', data[i:i + 4])[0]
        kind = data[i + 4:i + 8]
        chunks.append([kind, data[i + 8:i + 8 + length]])
        i += 12 + length
        if kind == b'IEND':
            break
    return chunks


def png_join(chunks, fix_crc=True):
    out = b'\x89PNG\r\n\x1a\n'
    for kind, body in chunks:
        if fix_crc:
            out += png_chunk(kind, body)
        else:
            out += struct.pack('>I', len(body)) + kind + body + b'\x00\x00\x00\x00'
    return out


def png_structural(rng, data):
    chunks = png_chunks(data)
    if not chunks or chunks[0][0] != b'IHDR':
        return generic_bytes(rng, data)
    ihdr = bytearray(chunks[0][1])
    kind = rng.choice(['size', 'size', 'depth', 'ctype', 'interlace', 'idat-flip',
                       'idat-cut', 'drop', 'dup-idat', 'length-lie', 'recompress-claim',
                       'plte', 'bad-crc'])
    if kind == 'size':
        w = rng.choice([0, 1, 100000, 65535, 2 ** 31 - 1, 2 ** 32 - 1, 16384,
                        struct.unpack('>I', ihdr[0:4])[0] * 2])
        h = rng.choice([0, 1, 100000, 65535, 2 ** 31 - 1, 2 ** 32 - 1, 16384,
                        struct.unpack('>I', ihdr[4:8])[0]])
        ihdr[0:8] = struct.pack('>II', w, h)
        chunks[0][1] = bytes(ihdr)
        return png_join(chunks), f'IHDR claims {w}x{h} (CRC fixed)'
    if kind == 'depth':
        d = rng.choice([0, 3, 7, 16, 32, 255])
        ihdr[8] = d
        chunks[0][1] = bytes(ihdr)
        return png_join(chunks), f'IHDR bit depth {d}'
    if kind == 'ctype':
        c = rng.choice([1, 2, 3, 4, 5, 6, 7, 255])
        ihdr[9] = c
        chunks[0][1] = bytes(ihdr)
        return png_join(chunks), f'IHDR colour type {c}'
    if kind == 'interlace':
        ihdr[12] = rng.choice([1, 2, 255])
        chunks[0][1] = bytes(ihdr)
        return png_join(chunks), f'IHDR interlace {ihdr[12]}'
    idats = [i for i, c in enumerate(chunks) if c[0] == b'IDAT']
    if kind in ('idat-flip', 'idat-cut', 'recompress-claim') and idats:
        i = rng.choice(idats)
        body = chunks[i][1]
        if kind == 'idat-flip' and body:
            new, what = m_flip_bits(rng, body)
            chunks[i][1] = new
            return png_join(chunks), f'IDAT {what} (CRC fixed)'
        if kind == 'idat-cut':
            n = rng.randrange(len(body) + 1)
            chunks[i][1] = body[:n]
            return png_join(chunks), f'IDAT cut to {n} bytes (CRC fixed)'
        if kind == 'recompress-claim':
            try:
                raw = zlib.decompress(b''.join(chunks[j][1] for j in idats))
            except zlib.error:
                return generic_bytes(rng, data)
            op = rng.choice(['filter', 'short', 'long'])
            if op == 'filter':
                raw = bytearray(raw)
                raw[0] = rng.choice([5, 255])
                raw = bytes(raw)
            elif op == 'short':
                raw = raw[:len(raw) // 2]
            else:
                raw = raw + b'\x00' * (len(raw) * 10)
            chunks = [c for j, c in enumerate(chunks) if j not in idats[1:]]
            chunks[idats[0]][1] = zlib.compress(raw, 9)
            return png_join(chunks), f'IDAT re-compressed, pixel data {op}'
    if kind == 'drop' and len(chunks) > 1:
        i = rng.randrange(len(chunks))
        what = chunks[i][0].decode(errors='replace')
        del chunks[i]
        return png_join(chunks), f'chunk {i} ({what}) removed'
    if kind == 'dup-idat' and idats:
        times = rng.choice([2, 100])
        i = idats[-1]
        chunks[i + 1:i + 1] = [chunks[i]] * times
        return png_join(chunks), f'last IDAT repeated x{times}'
    if kind == 'length-lie':
        i = rng.randrange(len(chunks))
        out = png_join(chunks)
        offset = 8 + sum(12 + len(c[1]) for c in chunks[:i])
        claim = rng.choice([2 ** 31 - 1, 2 ** 32 - 1, len(chunks[i][1]) + 1, 0])
        out = out[:offset] + struct.pack('>I', claim) + out[offset + 4:]
        return out, f'chunk {i} length claims {claim}'
    if kind == 'plte':
        chunks.insert(1, [b'PLTE', bytes(rng.randrange(256) for _ in range(rng.choice(
            [0, 3, 5, 768, 771])))])
        return png_join(chunks), 'a PLTE of odd length inserted'
    if kind == 'bad-crc':
        return png_join(chunks, fix_crc=False), 'every CRC zero'
    return generic_bytes(rng, data)


def gif_blocks(data):
    """Offsets of the parts of a GIF: (descriptor offsets, lzw-size offsets), or None."""
    if len(data) < 13:
        return None
    flags = data[10]
    i = 13
    if flags & 0x80:
        i += 3 * (2 << (flags & 7))
    descriptors = []
    while i < len(data):
        b = data[i]
        if b == 0x3b:
            break
        if b == 0x21:
            i += 2
            while i < len(data) and data[i]:
                i += data[i] + 1
            i += 1
        elif b == 0x2c:
            descriptors.append(i)
            lflags = data[i + 9] if i + 9 < len(data) else 0
            i += 10
            if lflags & 0x80:
                i += 3 * (2 << (lflags & 7))
            i += 1
            while i < len(data) and data[i]:
                i += data[i] + 1
            i += 1
        else:
            break
    return descriptors


def gif_structural(rng, data):
    desc = gif_blocks(data)
    if desc is None:
        return generic_bytes(rng, data)
    out = bytearray(data)
    kind = rng.choice(['screen', 'screen', 'frame', 'offset', 'lzw', 'flags', 'frames',
                       'no-trailer', 'subblock'])
    if kind == 'screen':
        w = rng.choice([0, 1, 65535, 20000, 16384])
        h = rng.choice([0, 1, 65535, 20000, 16384])
        out[6:10] = struct.pack('<HH', w, h)
        return bytes(out), f'logical screen claims {w}x{h}'
    if kind == 'flags':
        out[10] = rng.randrange(256)
        return bytes(out), f'screen flags 0x{out[10]:02x}'
    if not desc:
        return generic_bytes(rng, data)
    d = rng.choice(desc)
    if kind == 'frame':
        w = rng.choice([0, 65535, 20000, 1])
        h = rng.choice([0, 65535, 20000, 1])
        out[d + 5:d + 9] = struct.pack('<HH', w, h)
        return bytes(out), f'image descriptor at {d} claims {w}x{h}'
    if kind == 'offset':
        x = rng.choice([65535, 60000, 30000])
        y = rng.choice([65535, 60000, 30000])
        out[d + 1:d + 5] = struct.pack('<HH', x, y)
        return bytes(out), f'image descriptor at {d} placed at {x},{y}'
    lflags = out[d + 9]
    lzw_at = d + 10 + (3 * (2 << (lflags & 7)) if lflags & 0x80 else 0)
    if kind == 'lzw' and lzw_at < len(out):
        v = rng.choice([0, 1, 9, 12, 13, 255])
        out[lzw_at] = v
        return bytes(out), f'LZW minimum code size {v}'
    if kind == 'frames':
        end = data.rfind(b'\x3b')
        if end > d:
            times = rng.choice([10, 1000])
            block = data[d:end]
            return data[:end] + block * times + data[end:], f'image repeated x{times}'
    if kind == 'no-trailer':
        return data.rstrip(b'\x3b'), 'no trailer'
    if kind == 'subblock' and lzw_at + 1 < len(out):
        out[lzw_at + 1] = rng.choice([0, 255, 1])
        return bytes(out), f'first sub-block length {out[lzw_at + 1]}'
    return generic_bytes(rng, data)


def image_specials(png_seed):
    return [
        ('PNG 100000x100000 1-bit, claim only (data for 1000 rows)',
         png_with_size(png_bomb(100000, 1000, 0, 1), 100000, 100000)),
        ('PNG 100000x100000 RGBA, claim only (data for 10 rows)',
         png_with_size(png_bomb(100000, 10, 6, 8), 100000, 100000)),
        ('PNG 40000x40000 1-bit, real data (200 MB of pixels)', png_bomb(40000, 40000, 0, 1)),
        ('PNG 16000x16000 1-bit, real data', png_bomb(16000, 16000, 0, 1)),
        ('PNG 8000x8000 grey, real data (64 MB)', png_bomb(8000, 8000, 0, 8)),
        ('PNG 20000x20000 grey, real data (400 MB)', png_bomb(20000, 20000, 0, 8)),
        ('PNG 8000x8000 RGBA, real data (256 MB)', png_bomb(8000, 8000, 6, 8)),
        ('PNG 4000x4000 palette 1-bit', png_bomb(4000, 4000, 3, 1)),
        ('PNG 5600x5600 RGBA, real data (under Qt\'s 128 MB limit)', png_bomb(5600, 5600, 6, 8)),
        ('PNG 5000x5000 grey, real data', png_bomb(5000, 5000, 0, 8)),
        ('PNG 11000x11000 1-bit, real data', png_bomb(11000, 11000, 0, 1)),
        ('PNG 1x5000000 1-bit', png_bomb(1, 5000000, 0, 1)),
        ('PNG 50000000x1 grey', png_bomb(5000000, 1, 0, 8)),
        ('PNG 2^31-1 square claim', png_with_size(png_seed, 2 ** 31 - 1, 2 ** 31 - 1)),
        ('PNG 65536x65536 claim', png_with_size(png_seed, 65536, 65536)),
        ('PNG signature only [refuse]', b'\x89PNG\r\n\x1a\n'),
        ('GIF header only [refuse]', b'GIF89a'),
        ('GIF 65535x65535 screen, no image', b'GIF89a' + struct.pack('<HHBBB', 65535, 65535,
                                                                    0, 0, 0) + b'\x3b'),
        ('JPEG SOI only [refuse]', b'\xff\xd8\xff\xe0'),
        ('JPEG SOF claiming 65535x65535', b'\xff\xd8\xff\xc0\x00\x11\x08\xff\xff\xff\xff\x03'
         b'\x01\x22\x00\x02\x11\x01\x03\x11\x01\xff\xd9'),
        ('image of one colour [refuse]', png_from_rows(64, 64, lambda y: b'\x00' + b'\x80' * 64,
                                                        0, 8)),
        ('checkerboard 512x512 (many specks)', png_from_rows(
            512, 512, lambda y: b'\x00' + (b'\xaa' if y % 2 else b'\x55') * 64, 0, 1)),
        ('stripes 1024x1024 (1024 outlines)', png_from_rows(
            1024, 1024, lambda y: b'\x00' + (b'\xff' if (y // 4) % 2 else b'\x00') * 128, 0, 1)),
    ]


# ----------------------------------------------------------------------------------------
# Projects
# ----------------------------------------------------------------------------------------

PROJECT_TARGETS = [
    (('version',), ['0', '6', '99', '-1', '1.5', '"5"', 'null', '1e308', '2147483648']),
    (('format',), ['"inkrig-projec"', '5', 'null', '"inkrig-rig-report"']),
    (('nextStrokeId',), ['0', '-1', '1e308', '9223372036854775807', '1.5', '"7"']),
    (('animation', 'framesPerSecond'), ['0', '1e-300', '1e308', '-12', '1001', '0.5', '1000',
                                        '1', 'NaN', '0.999']),
    (('animation', 'length'), ['1e300', '1e7', '1e6', '33334', '10000', '-1', '0', '1e-300',
                               '33333.3', 'Infinity']),
    (('animation', 'looping'), ['"yes"', '1', 'null']),
    (('inflation', 'rings'), ['0', '-1', '1e9', '1000', '65536', '2.5']),
    (('inflation', 'smoothingPasses'), ['1e9', '100000', '-1', '1000']),
    (('inflation', 'spacing'), ['1e-300', '1e-9', '1e308', '-1', '1e7']),
    (('inflation', 'relativeSpacing'), ['1e-300', '1e-9', '0', '1e3', '-0.5']),
    (('inflation', 'amount'), ['1e308', '-1', '0', '1e-300', '1e7']),
    (('inflation', 'mode'), ['"Teddy"', '""', '1']),
    (('joints', 'sensitivity'), ['1e308', '0', '-1', '1e-300']),
    (('joints', 'minPartSize'), ['-1', '1e308', '1e9']),
    (('joints', 'chainAspect'), ['1e308', '0', '-1']),
    (('joints', 'chainSpacing'), ['0', '1e-300', '-1', '1e308']),
    (('joints', 'bendAngle'), ['-1', '1e308', '7', 'NaN']),
    (('jointTypes', 'hingeLimit'), ['-1', '4', '1e308', '3.141592653589793']),
    (('jointTypes', 'ballSwing'), ['-1', '4', '1e308']),
    (('jointTypes', 'hingeAspect'), ['-1', '0', '1e308']),
    (('weights', 'blend'), ['-1', '1e308', '1e9']),
    (('weights', 'method'), ['"paper "', '""', 'null']),
    (('motion', 'clip'), ['"/etc/passwd"', '"../../../../etc/shadow"', '""', '"/dev/zero"',
                          '"/proc/self/mem"']),
    (('motion', 'flatThreshold'), ['-1', '1e308', 'NaN']),
    (('motion', 'plane'), ['"4d"', 'null']),
]


def project_targeted(rng, doc):
    if not isinstance(doc, dict):
        return None
    if rng.random() < 0.5:
        path, values = rng.choice(PROJECT_TARGETS)
        parent = doc
        for p in path[:-1]:
            if not isinstance(parent, dict) or p not in parent:
                return None
            parent = parent[p]
        if not isinstance(parent, dict):
            return None
        value = rng.choice(values)
        parent[path[-1]] = Raw(value)
        return doc, f'{path_text(path)} = {value}'
    kind = rng.choice(['stroke-ids', 'stroke-points', 'joint-names', 'pose-rotations',
                       'track-keys', 'key-times', 'quaternion', 'interp', 'edits', 'mapping',
                       'v1-frames', 'track-count'])
    strokes = doc.get('strokes')
    anim = doc.get('animation') if isinstance(doc.get('animation'), dict) else None
    if kind == 'stroke-ids' and isinstance(strokes, list) and len(strokes) > 1:
        strokes[1]['id'] = strokes[0].get('id', 1)
        return doc, 'strokes[1].id = strokes[0].id (duplicate id)'
    if kind == 'stroke-points' and isinstance(strokes, list) and strokes:
        i = rng.randrange(len(strokes))
        pts = strokes[i].get('points')
        if isinstance(pts, list) and pts:
            op = rng.choice(['huge', 'empty', 'two', 'tiny', 'many'])
            if op == 'huge':
                pts[rng.randrange(len(pts))] = [Raw('1e308'), 0]
            elif op == 'empty':
                strokes[i]['points'] = []
            elif op == 'two':
                strokes[i]['points'] = pts[:2]
            elif op == 'tiny':
                strokes[i]['points'] = [[p[0] * 1e-300, p[1] * 1e-300] for p in pts
                                        if isinstance(p, list) and len(p) >= 2]
            else:
                strokes[i]['points'] = pts * 1000
            return doc, f'strokes[{i}].points {op}'
    if kind == 'joint-names' and isinstance(doc.get('jointNames'), list) and doc['jointNames']:
        names = doc['jointNames'][0]
        if isinstance(names, list) and names:
            op = rng.choice(['drop', 'dup', 'add', 'rename'])
            if op == 'drop':
                names.pop()
            elif op == 'dup':
                names.append(names[0])
            elif op == 'add':
                names.extend(f'extra_{k}' for k in range(rng.choice([1, 1000])))
            else:
                names[0] = rng.choice(['', 'x' * 10000, 'limb_1_joint_1'])
            return doc, f'jointNames[0] {op}'
    if kind == 'pose-rotations' and isinstance(doc.get('poses'), list) and doc['poses']:
        pose = doc['poses'][0]
        rot = pose.get('rotations') if isinstance(pose, dict) else None
        if isinstance(rot, list) and rot:
            op = rng.choice(['drop', 'add', 'zero', 'nan', 'short'])
            if op == 'drop':
                rot.pop()
            elif op == 'add':
                rot.extend([[0, 0, 0, 1]] * 100)
            elif op == 'zero':
                rot[0] = [0, 0, 0, 0]
            elif op == 'nan':
                rot[0] = [Raw('1e308'), Raw('1e308'), 0, 1]
            else:
                rot[0] = [0, 0, 1]
            return doc, f'poses[0].rotations {op}'
    if anim and kind in ('track-keys', 'key-times', 'quaternion', 'interp', 'track-count'):
        tracks = anim.get('tracks')
        if isinstance(tracks, list) and tracks:
            t = rng.randrange(len(tracks))
            keys = tracks[t]
            if kind == 'track-count':
                if rng.random() < 0.5:
                    tracks.pop()
                    return doc, 'one track fewer than joints'
                tracks.extend([keys] * rng.choice([1, 100]))
                return doc, 'more tracks than joints'
            if isinstance(keys, list) and keys and isinstance(keys[0], list):
                k = rng.randrange(len(keys))
                key = keys[k]
                if kind == 'track-keys':
                    op = rng.choice(['short', 'long', 'many', 'none'])
                    if op == 'short':
                        keys[k] = key[:3]
                    elif op == 'long':
                        keys[k] = key + [0]
                    elif op == 'many':
                        tracks[t] = keys * 1000
                    else:
                        tracks[t] = []
                    return doc, f'tracks[{t}] key {k} {op}'
                if kind == 'key-times':
                    value = rng.choice(['-1', '1e308', '1e300', 'NaN', '0', '1e-300', '1e7'])
                    keys[k][0] = Raw(value)
                    return doc, f'tracks[{t}][{k}] time = {value}'
                if kind == 'quaternion' and len(key) >= 5:
                    keys[k][1:5] = [0, 0, 0, 0] if rng.random() < 0.5 else \
                        [Raw('1e308'), 0, 0, Raw('1e308')]
                    return doc, f'tracks[{t}][{k}] quaternion zero or huge'
                if kind == 'interp':
                    keys[k][-1] = rng.choice(['cubic', '', 'LINEAR', 5])
                    return doc, f'tracks[{t}][{k}] interpolation {keys[k][-1]!r}'
    if kind == 'edits' and isinstance(doc.get('jointEdits'), list) and doc['jointEdits']:
        e = rng.choice(doc['jointEdits'])
        op = rng.choice(['at', 'kind', 'limits'])
        if op == 'at':
            e['at'] = [Raw('1e308'), Raw('-1e308')]
        elif op == 'kind':
            e['kind'] = rng.choice(['explode', '', None])
        else:
            e['limits'] = {'min': 1, 'max': -1, 'swing': -5, 'twist': Raw('1e308')}
        return doc, f'a joint edit: {op} mutated'
    if kind == 'mapping' and isinstance(doc.get('motion'), dict):
        mapping = doc['motion'].get('mapping')
        if isinstance(mapping, list) and mapping:
            mapping[0]['joint'] = rng.choice(['nonexistent', '', 'root'])
            mapping.append(dict(mapping[0]))
            return doc, 'motion.mapping entry renamed and duplicated'
    if kind == 'v1-frames' and anim and isinstance(anim.get('frames'), list):
        anim['framesPerSecond'] = Raw(rng.choice(['0', '1e-300', '-1']))
        return doc, f'v1 frames with fps {anim["framesPerSecond"].text}'
    return None


def newest_project_version(checkout):
    """kProjectFormatVersion, as the checkout's project_file.h says it."""
    header = os.path.join(checkout, 'libs/document/include/inkrig/document/project_file.h')
    with open(header, encoding='utf-8') as f:
        found = re.search(r'constexpr int kProjectFormatVersion = (\d+);', f.read())
    if not found:
        raise SystemExit('campaign: no kProjectFormatVersion in ' + header)
    return int(found.group(1))


def project_specials(v5, newest):
    doc = json.loads(v5)
    out = []

    def variant(what, fn):
        d = json.loads(json.dumps(doc))
        fn(d)
        out.append((what, dump_json(d)))

    variant('animation.length 1e300 (issue 17 #3) [refuse]',
            lambda d: d['animation'].__setitem__('length', Raw('1e300')))
    variant('animation.length 16666 at 30 fps (at the bound)',
            lambda d: (d['animation'].__setitem__('length', 16666),
                       d['animation'].__setitem__('framesPerSecond', 30)))
    variant('animation.length 1e6 at 12 fps', lambda d: d['animation'].__setitem__(
        'length', Raw('1e6')))
    variant('framesPerSecond 1e-300 (issue 17 #2) [refuse]', lambda d: d['animation'].__setitem__(
        'framesPerSecond', Raw('1e-300')))
    variant('jointTypes.hingeLimit -1 (issue 17 #7) [refuse]',
            lambda d: d['jointTypes'].__setitem__('hingeLimit', -1))
    variant('nextStrokeId 0', lambda d: d.__setitem__('nextStrokeId', 0))
    def strokes(d, n, dx):
        d['strokes'] = [{'id': k + 1, 'hole': False,
                         'points': [[dx * (k % 40), dx * (k // 40)], [dx * (k % 40) + 10, dx * (k // 40)],
                                    [dx * (k % 40), dx * (k // 40) + 10]]}
                        for k in range(n)]
        d['nextStrokeId'] = n + 1
        d['poses'] = []
        d['jointNames'] = []
        d['jointEdits'] = []
        d.pop('animation', None)
        d.pop('motion', None)

    variant('1001 disjoint strokes [refuse]', lambda d: strokes(d, 1001, 30))
    variant('1000 disjoint strokes (at the bound)', lambda d: strokes(d, 1000, 30))
    variant('10001 strokes on top of each other [refuse]', lambda d: strokes(d, 10001, 0))
    variant('stroke with a 1e300 point [refuse]', lambda d: d['strokes'][0]['points'].__setitem__(
        0, [Raw('1e300'), 0]))
    variant('no strokes', lambda d: strokes(d, 0, 0))
    variant('version %d (newer than this build) [refuse]' % (newest + 1),
            lambda d: d.__setitem__('version', newest + 1))
    variant('version %d (the newest)' % newest, lambda d: d.__setitem__('version', newest))
    variant('smoothingPasses 1e9', lambda d: d['inflation'].__setitem__(
        'smoothingPasses', Raw('1000000000')))
    variant('rings 1e9', lambda d: d['inflation'].__setitem__('rings', Raw('1000000000')))
    variant('rings 100000', lambda d: d['inflation'].__setitem__('rings', 100000))
    variant('relativeSpacing 1e-300', lambda d: d['inflation'].__setitem__(
        'relativeSpacing', Raw('1e-300')))
    variant('a track of 1000000 keys', lambda d: (
        d['animation']['tracks'].__setitem__(
            0, [[k / 1000.0, 0, 0, 0, 1, 'linear'] for k in range(1000000)]),
        d['animation'].__setitem__('length', 1000)))
    variant('keys out of order', lambda d: d['animation']['tracks'][0].reverse())
    out.append(('deep nesting 100000 [refuse]',
                b'{"format": "inkrig-project", "version": 5, "x": ' + b'[' * 100000 +
                b']' * 100000 + b'}'))
    out.append(('empty object [refuse]', b'{}'))
    out.append(('empty file [refuse]', b''))
    out.append(('just a number [refuse]', b'1e308'))
    return out


# ----------------------------------------------------------------------------------------
# Edge mutations: inputs that stay within every documented bound, so that most are accepted
# and their outputs are checked (odd but legal values, degenerate but valid geometry).
# ----------------------------------------------------------------------------------------

def m_edge_numbers(rng, data):
    """Numbers changed to legal extremes near their own value."""
    matches = list(NUMBER_RE.finditer(data))
    if not matches:
        return data, 'edge numbers (none found)'
    n = rng.choice([1, 1, 2, 5, 20])
    chosen = sorted(rng.sample(matches, min(n, len(matches))), key=lambda m: m.start())
    out = bytearray()
    last = 0
    what = []
    for m in chosen:
        try:
            x = float(m.group())
        except ValueError:
            continue
        kind = rng.choice(['eps', 'neg', 'x1000', '/1000', 'zero', 'near-bound', 'subnormal',
                           'negzero', 'digits'])
        value = {'eps': repr(x * (1 + 1e-12) + 1e-12), 'neg': repr(-x), 'x1000': repr(x * 1000),
                 '/1000': repr(x / 1000), 'zero': '0', 'subnormal': '1e-310',
                 'near-bound': rng.choice(['9999999', '-9999999', '9999999.999']),
                 'negzero': '-0.0', 'digits': f'{x:.25f}'}[kind]
        out += data[last:m.start()] + value.encode()
        last = m.end()
        what.append(f'{m.group().decode()}->{value}')
    out += data[last:]
    return bytes(out), 'edge numbers ' + ' '.join(what[:6])


def edge_points(rng, points, label):
    """A legal but awkward change of one outline's points, in place; the description."""
    pts = [p for p in points if isinstance(p, list) and len(p) >= 2 and
           all(isinstance(v, (int, float)) for v in p[:2])]
    if len(pts) < 3 or len(pts) != len(points):
        return None
    kind = rng.choice(['near-duplicate', 'spike', 'reverse', 'rotate', 'collinear', 'jitter',
                       'drop-points', 'notch', 'pressure'])
    i = rng.randrange(len(pts))
    if kind == 'near-duplicate':
        p = pts[i]
        points.insert(i + 1, [p[0] + 1e-12, p[1] - 1e-12] + p[2:])
    elif kind == 'spike':
        p, q = pts[i], pts[(i + 1) % len(pts)]
        mid = [(p[0] + q[0]) / 2, (p[1] + q[1]) / 2]
        dx, dy = q[1] - p[1], p[0] - q[0]
        reach = rng.choice([10, 1000, 100000])
        norm = math.hypot(dx, dy) or 1.0
        points.insert(i + 1, [mid[0] + dx / norm * reach, mid[1] + dy / norm * reach])
    elif kind == 'reverse':
        points.reverse()
    elif kind == 'rotate':
        points[:] = points[i:] + points[:i]
    elif kind == 'collinear':
        p, q = pts[i], pts[(i + 1) % len(pts)]
        extra = [[p[0] + (q[0] - p[0]) * k / 50, p[1] + (q[1] - p[1]) * k / 50]
                 for k in range(1, 50)]
        points[i + 1:i + 1] = extra
    elif kind == 'jitter':
        r = random.Random(rng.random())
        for p in points:
            p[0] += r.uniform(-0.3, 0.3)
            p[1] += r.uniform(-0.3, 0.3)
    elif kind == 'drop-points':
        keep = max(3, len(points) // rng.choice([2, 10, 50]))
        step = max(1, len(points) // keep)
        points[:] = points[::step]
    elif kind == 'notch':
        p, q = pts[i], pts[(i + 1) % len(pts)]
        c = [sum(v[0] for v in pts) / len(pts), sum(v[1] for v in pts) / len(pts)]
        mid = [(p[0] + q[0]) / 2, (p[1] + q[1]) / 2]
        t = rng.choice([0.5, 0.9, 0.99])
        points.insert(i + 1, [mid[0] + (c[0] - mid[0]) * t, mid[1] + (c[1] - mid[1]) * t])
    elif kind == 'pressure':
        for p in points:
            del p[2:]
            p.append(rng.choice([0.0, 1.0, 0.5, 1e-9]))
    return f'{label} {kind} at {i}'


def scale_all(doc_points, factor, shift):
    for pts in doc_points:
        for p in pts:
            if isinstance(p, list) and len(p) >= 2 and all(isinstance(v, (int, float))
                                                           for v in p[:2]):
                p[0] = p[0] * factor + shift
                p[1] = p[1] * factor + shift


def outline_edge(rng, data):
    try:
        doc = json.loads(data)
        outlines = doc['outlines']
        lists = [o['points'] if isinstance(o, dict) else o for o in outlines]
    except (ValueError, KeyError, TypeError):
        return m_edge_numbers(rng, data)
    if not lists:
        return m_edge_numbers(rng, data)
    kind = rng.choice(['points', 'points', 'points', 'scale', 'numbers', 'hole', 'overlap',
                       'far-apart', 'version'])
    if kind == 'points':
        i = rng.randrange(len(lists))
        what = edge_points(rng, lists[i], f'outlines[{i}]')
        if what:
            return dump_json(doc), what
    if kind == 'scale':
        factor, shift = rng.choice([(1e-6, 0), (1e-4, 0), (1e3, 0), (1.0, 9.9e6),
                                    (1.0, -9.9e6), (1e4, 0), (1.0, 0.1)])
        scale_all(lists, factor, shift)
        return dump_json(doc), f'every point x{factor} + {shift}'
    if kind == 'hole':
        pts = [p for p in lists[0] if isinstance(p, list) and len(p) >= 2]
        if len(pts) >= 3:
            cx = sum(p[0] for p in pts) / len(pts)
            cy = sum(p[1] for p in pts) / len(pts)
            r = rng.choice([0.5, 2.0, 5.0])
            doc['outlines'].append({'points': [[cx + r * math.cos(a / 8 * math.pi),
                                                cy + r * math.sin(a / 8 * math.pi)]
                                               for a in range(16)], 'hole': True})
            return dump_json(doc), f'a hole of radius {r} at the centroid'
    if kind == 'overlap':
        i = rng.randrange(len(lists))
        dx = rng.choice([1e-9, 0.5, 5.0])
        copy_pts = [[p[0] + dx, p[1]] + p[2:] for p in lists[i]
                    if isinstance(p, list) and len(p) >= 2]
        doc['outlines'].append(copy_pts)
        return dump_json(doc), f'outlines[{i}] again, moved by {dx}'
    if kind == 'far-apart':
        i = rng.randrange(len(lists))
        copy_pts = [[p[0] + 9e6, p[1] - 9e6] for p in lists[i]
                    if isinstance(p, list) and len(p) >= 2]
        doc['outlines'].append(copy_pts)
        return dump_json(doc), f'outlines[{i}] again, 9e6 away'
    if kind == 'version':
        doc['version'] = 1
        return dump_json(doc), 'version 1'
    return m_edge_numbers(rng, data)


PROJECT_EDGES = [
    (('inflation', 'rings'), ['2', '64', '3']),
    (('inflation', 'smoothingPasses'), ['0', '20']),
    (('inflation', 'amount'), ['0.001', '100', '0.05']),
    (('inflation', 'relativeSpacing'), ['0.001', '0.2', '0.05']),
    (('inflation', 'mode'), ['"teddy"', '"smooth"']),
    (('inflation', 'prune'), ['false']),
    (('inflation', 'fillHoles'), ['false']),
    (('joints', 'sensitivity'), ['0.01', '100', '5']),
    (('joints', 'chains'), ['false']),
    (('joints', 'symmetric'), ['false', 'true']),
    (('joints', 'bendAngle'), ['0', '3.14']),
    (('jointTypes', 'hingeLimit'), ['0', '3.141592653589793']),
    (('jointTypes', 'chainLimit'), ['0', '3.141592653589793']),
    (('jointTypes', 'ballSwing'), ['0', '3.141592653589793']),
    (('jointTypes', 'ballTwist'), ['0', '3.141592653589793']),
    (('weights', 'method'), ['"paper"', '"smooth"']),
    (('animation', 'framesPerSecond'), ['1', '1000', '24']),
    (('animation', 'looping'), ['true']),
    (('animation', 'length'), ['0', '0.001', '100']),
    (('motion', 'plane'), ['"3d"', '"sketch"']),
    (('motion', 'view'), ['"front"', '"side"']),
]


def project_edge(rng, data):
    try:
        doc = json.loads(data)
    except ValueError:
        return m_edge_numbers(rng, data)
    if not isinstance(doc, dict):
        return m_edge_numbers(rng, data)
    kind = rng.choice(['field', 'field', 'stroke', 'stroke', 'numbers', 'pose'])
    if kind == 'field':
        path, values = rng.choice(PROJECT_EDGES)
        parent = doc
        for p in path[:-1]:
            parent = parent.get(p) if isinstance(parent, dict) else None
        if isinstance(parent, dict) and path[-1] in parent:
            value = rng.choice(values)
            parent[path[-1]] = Raw(value)
            return dump_json(doc), f'{path_text(path)} = {value}'
    if kind == 'stroke' and isinstance(doc.get('strokes'), list) and doc['strokes']:
        i = rng.randrange(len(doc['strokes']))
        stroke = doc['strokes'][i]
        if isinstance(stroke, dict) and isinstance(stroke.get('points'), list):
            what = edge_points(rng, stroke['points'], f'strokes[{i}].points')
            if what:
                return dump_json(doc), what
    if kind == 'pose' and isinstance(doc.get('poses'), list) and doc['poses']:
        pose = doc['poses'][0]
        if isinstance(pose, dict) and isinstance(pose.get('rotations'), list):
            for q in pose['rotations']:
                if isinstance(q, list) and len(q) == 4:
                    q[:] = rng.choice([[0, 0, 1, 0], [0.5, 0.5, 0.5, 0.5], [1e-9, 0, 0, 1],
                                       [0, 0, 0, -1], [0, 0, 1e6, 1e6]])
            return dump_json(doc), 'poses[0] rotations: odd but valid quaternions'
    return m_edge_numbers(rng, data)


def bvh_columns(head):
    """[(line index, first column, channel count)] of the CHANNELS lines, in order."""
    out = []
    column = 0
    for i, line in enumerate(lines_of(head)):
        parts = line.split()
        if parts and parts[0] == b'CHANNELS' and len(parts) > 1 and parts[1].isdigit():
            out.append((i, column, int(parts[1])))
            column += int(parts[1])
    return out


def bvh_edge(rng, data):
    head, motion = bvh_split(data)
    if not motion:
        return m_edge_numbers(rng, data)
    hlines = lines_of(head)
    mlines = lines_of(motion)
    rows = [i for i, x in enumerate(mlines)
            if x.strip() and not x.strip().startswith((b'MOTION', b'Frames', b'Frame Time'))]
    kind = rng.choice(['zero-offset', 'tiny-offset', 'big-rotation', 'still', 'add-position',
                       'remove-channels', 'reorder', 'numbers', 'fast', 'slow'])
    if kind in ('zero-offset', 'tiny-offset'):
        offs = [i for i, x in enumerate(hlines) if x.strip().startswith(b'OFFSET')]
        if offs:
            i = rng.choice(offs)
            hlines[i] = b'\tOFFSET ' + (b'0 0 0' if kind == 'zero-offset' else
                                         b'1e-12 -1e-12 0')
            return b'\n'.join(hlines) + motion, f'{kind} at line {i + 1}'
    if kind == 'big-rotation' and rows:
        value = rng.choice(['1000000', '-9999999', '360', '720.5', '1e-300'])
        n = 0
        for i in rows:
            parts = mlines[i].split()
            for j in range(3, len(parts), rng.choice([3, 7, 11])):
                parts[j] = value.encode()
                n += 1
            mlines[i] = b' '.join(parts)
        return head + b'\n'.join(mlines), f'{n} rotation values = {value}'
    if kind == 'still' and rows:
        first = mlines[rows[0]]
        for i in rows:
            mlines[i] = first
        return head + b'\n'.join(mlines), 'every row the same (no motion)'
    cols = bvh_columns(head)
    if kind in ('add-position', 'remove-channels', 'reorder') and cols and rows:
        line, start, count = rng.choice(cols)
        parts = hlines[line].split()
        names = parts[2:2 + count]
        if kind == 'add-position' and b'Xposition' not in names:
            hlines[line] = b'\tCHANNELS %d Xposition Yposition Zposition ' % (count + 3) + \
                b' '.join(names)
            extra = rng.choice([b'0 0 0', b'0 1000 0', b'9999999 0 0'])
            for i in rows:
                values = mlines[i].split()
                values[start:start] = extra.split()
                mlines[i] = b' '.join(values)
            return b'\n'.join(hlines) + b'\n'.join(mlines), \
                f'position channels ({extra.decode()}) added at line {line + 1}'
        if kind == 'remove-channels' and count:
            hlines[line] = b'\tCHANNELS 0'
            for i in rows:
                values = mlines[i].split()
                del values[start:start + count]
                mlines[i] = b' '.join(values)
            return b'\n'.join(hlines) + b'\n'.join(mlines), \
                f'channels of line {line + 1} removed (with their columns)'
        if kind == 'reorder' and count > 1:
            shuffled = list(names)
            rng.shuffle(shuffled)
            hlines[line] = b'\tCHANNELS %d ' % count + b' '.join(shuffled)
            return b'\n'.join(hlines) + motion, f'channel order at line {line + 1} shuffled'
    if kind in ('fast', 'slow'):
        value = b'0.001' if kind == 'fast' else b'1'
        for i, x in enumerate(mlines):
            if x.strip().startswith(b'Frame Time'):
                mlines[i] = b'Frame Time: ' + value
        return head + b'\n'.join(mlines), f'Frame Time: {value.decode()}'
    return m_edge_numbers(rng, data)


def svg_edge(rng, data):
    text = data.decode('utf-8', errors='replace')
    i = text.find('<svg')
    j = text.find('>', i)
    if i < 0 or j < 0:
        return m_edge_numbers(rng, data)
    kind = rng.choice(['stroke-only', 'opacity', 'evenodd', 'wrap-transform', 'aspect',
                       'far-viewbox', 'numbers', 'units'])
    body_start = j + 1
    body_end = text.rfind('</svg>')
    if body_end < body_start:
        return m_edge_numbers(rng, data)
    body = text[body_start:body_end]
    if kind == 'stroke-only':
        body = f'<g fill="none" stroke="black" stroke-width="{rng.choice([1, 5, 20])}">' + \
            body + '</g>'
        what = 'drawn as strokes only'
    elif kind == 'opacity':
        body = f'<g opacity="{rng.choice([0.5, 0.1, 0.01])}">' + body + '</g>'
        what = 'under a group opacity'
    elif kind == 'evenodd':
        body = '<g fill-rule="evenodd">' + body + '</g>'
        what = 'even-odd fill'
    elif kind == 'wrap-transform':
        t = rng.choice(['rotate(45 50 50)', 'scale(0.001)', 'scale(1000)', 'skewX(60)',
                        'translate(1e6 1e6)', 'scale(-1 1)', 'matrix(0 1 1 0 0 0)'])
        body = f'<g transform="{t}">' + body + '</g>'
        what = f'wrapped in transform {t}'
    elif kind == 'aspect':
        tag = text[i:j] + ' preserveAspectRatio="none"'
        tag = re.sub(r'\s(width|height)="[^"]*"', '', tag)
        tag += rng.choice([' width="1000" height="1"', ' width="1" height="1000"',
                           ' width="10000" height="10000"'])
        return (text[:i] + tag + text[j:]).encode(), 'stretched by width/height'
    elif kind == 'far-viewbox':
        m = re.search(r'viewBox="([^"]*)"', text[i:j])
        if m:
            parts = m.group(1).replace(',', ' ').split()
            if len(parts) == 4:
                try:
                    x, y = float(parts[0]) + 1e6, float(parts[1]) + 1e6
                except ValueError:
                    return m_edge_numbers(rng, data)
                body = '<g transform="translate(1000000 1000000)">' + body + '</g>'
                tag = text[i:j].replace(m.group(0), f'viewBox="{x} {y} {parts[2]} {parts[3]}"')
                return (text[:i] + tag + '>' + body + text[body_end:]).encode(), \
                    'viewBox and drawing moved by 1e6'
        return m_edge_numbers(rng, data)
    elif kind == 'units':
        tag = re.sub(r'\s(width|height)="[^"]*"', '', text[i:j])
        tag += rng.choice([' width="10mm" height="10mm"', ' width="100%" height="50%"',
                           ' width="2in" height="1pt"', ' width="0.5" height="0.5"'])
        return (text[:i] + tag + text[j:]).encode(), 'width/height in other units'
    else:
        return m_edge_numbers(rng, data)
    return (text[:body_start] + body + text[body_end:]).encode(), what


def image_edge(rng, data, seeds):
    """A legal variant of a synthetic silhouette: other PNG kinds, specks, borders, sizes."""
    grids = seeds.grids
    name, grid = rng.choice(grids)
    kind = rng.choice(['ct4', '16-bit', 'trns', 'invert', 'specks', 'border', 'tiny', 'big',
                       'thin-line', 'gif'])
    h, w = len(grid), len(grid[0])
    if kind == 'ct4':
        rows = [b'\x00' + b''.join(b'\x10\xff' if v else b'\xf0\x00' for v in row)
                for row in grid]
        return png_from_rows(w, h, lambda y: rows[y], 4, 8), f'{name}: grey+alpha PNG'
    if kind == '16-bit':
        rows = [b'\x00' + b''.join(b'\x00\x00' if v else b'\xff\xff' for v in row)
                for row in grid]
        return png_from_rows(w, h, lambda y: rows[y], 0, 16), f'{name}: 16-bit grey PNG'
    if kind == 'trns':
        rows = [b'\x00' + bytes(1 if v else 0 for v in row) for row in grid]
        extra = png_chunk(b'PLTE', b'\xff\xff\xff\x10\x10\x10') + png_chunk(b'tRNS', b'\x00')
        return png_from_rows(w, h, lambda y: rows[y], 3, 8, extra), f'{name}: palette + tRNS'
    if kind == 'invert':
        return png_from_grid([[not v for v in row] for row in grid], 0), \
            f'{name}: inverted (figure is the ground)'
    if kind == 'specks':
        r = random.Random(rng.random())
        g = [list(row) for row in grid]
        for _ in range(r.choice([5, 50, 500])):
            g[r.randrange(h)][r.randrange(w)] ^= True
        return png_from_grid(g, 0), f'{name}: with random specks'
    if kind == 'border':
        g = [list(row) for row in grid]
        for x in range(w):
            g[0][x] = g[h - 1][x] = True
        for y in range(h):
            g[y][0] = g[y][w - 1] = True
        return png_from_grid(g, 0), f'{name}: a 1-pixel frame around'
    if kind == 'tiny':
        size = rng.choice([1, 2, 3, 4])
        return png_from_grid([[True] * size for _ in range(size)], 0), f'{size}x{size} figure'
    if kind == 'big':
        g = [[v for v in row for _ in range(8)] for row in grid for _ in range(8)]
        return png_from_grid(g, 6), f'{name}: scaled x8 ({w * 8}x{h * 8} RGBA)'
    if kind == 'thin-line':
        g = [list(row) for row in grid]
        y = h // 2
        for x in range(w):
            g[y][x] = True
        return png_from_grid(g, 0), f'{name}: a 1-pixel line across'
    return gif_from_grid(grid), f'{name}: GIF'


# ----------------------------------------------------------------------------------------
# Seeds
# ----------------------------------------------------------------------------------------

class Seeds:
    def __init__(self, checkout, shared, inkrig, env, work):
        self.checkout = checkout
        self.by_format = {f: [] for f in FORMATS}
        self.walk = open(os.path.join(checkout, 'resources/motions/walk.bvh'), 'rb').read()
        self._bvh(checkout, shared)
        self._outlines(checkout)
        self._svg(checkout, shared)
        self._images(checkout, shared)
        self._projects(checkout, inkrig, env, work)

    def add(self, fmt, name, data, input_name=None):
        self.by_format[fmt].append((name, data, input_name or INPUT_NAMES[fmt]))

    def _bvh(self, checkout, shared):
        for path in sorted(glob_files(os.path.join(checkout, 'resources/motions'), '.bvh')):
            data = open(path, 'rb').read()
            name = os.path.relpath(path, checkout)
            self.add('bvh', name + ' (first 12 frames)', bvh_keep_frames(data, 12))
            self.add('bvh', name + ' (first 3 frames)', bvh_keep_frames(data, 3))
        self.add('bvh', 'resources/motions/walk.bvh (whole)', self.walk)
        if shared and os.path.isdir(os.path.join(shared, 'bvh')):
            for path in sorted(glob_files(os.path.join(shared, 'bvh'), '.bvh')):
                data = open(path, 'rb').read()
                self.add('bvh', 'shared/' + os.path.basename(path) + ' (first 8 frames)',
                         bvh_keep_frames(data, 8))

    def _outlines(self, checkout):
        paths = glob_files(os.path.join(checkout, 'resources'), '.json') + \
            glob_files(os.path.join(checkout, 'tests'), '.json')
        for path in sorted(paths):
            data = open(path, 'rb').read()
            try:
                doc = json.loads(data)
            except ValueError:
                continue
            if isinstance(doc, dict) and 'outlines' in doc:
                self.add('outline', os.path.relpath(path, checkout), data)
        self.add('outline', 'synthetic triangle', b'{"outlines": [[[0,0],[100,0],[0,100]]]}')
        self.add('outline', 'synthetic ring with hole (object form)', json.dumps(
            {'version': 1, 'outlines': [
                {'points': circle(40, 50.0), 'pressure': [0.5] * 40, 'hole': False},
                {'points': circle(20, 20.0), 'hole': True}]}).encode())
        self.add('outline', 'synthetic two overlapping circles', json.dumps(
            {'outlines': [circle(30, 40.0), circle(30, 30.0, 50.0)]}).encode())

    def _svg(self, checkout, shared):
        paths = glob_files(os.path.join(checkout, 'resources'), '.svg') + \
            glob_files(os.path.join(checkout, 'tests'), '.svg')
        for path in sorted(paths):
            self.add('svg', os.path.relpath(path, checkout), open(path, 'rb').read())
        if shared and os.path.isdir(os.path.join(shared, 'shapes')):
            for path in sorted(glob_files(os.path.join(shared, 'shapes'), '.svg')):
                self.add('svg', 'shared/' + os.path.basename(path), open(path, 'rb').read())
        for name, data in sorted(SVG_SEEDS.items()):
            self.add('svg', name, data)

    def _images(self, checkout, shared):
        for ext in ('.png', '.gif'):
            for path in sorted(glob_files(os.path.join(checkout, 'resources'), ext) +
                               glob_files(os.path.join(checkout, 'tests'), ext)):
                if os.path.getsize(path) <= 256 * KB:
                    self.add('image', os.path.relpath(path, checkout), open(path, 'rb').read(),
                             'image' + ext)
        if shared and os.path.isdir(os.path.join(shared, 'shapes')):
            for ext in ('.png', '.gif'):
                for path in sorted(glob_files(os.path.join(shared, 'shapes'), ext)):
                    self.add('image', 'shared/' + os.path.basename(path),
                             open(path, 'rb').read(), 'image' + ext)
        # Silhouettes of the bundled sketches, in several PNG kinds and as GIF.
        sketches = ['egg', 'doll', 'hand', 'sea_star']
        self.grids = []
        kinds = [(0, 'grey'), (6, 'rgba'), (3, 'palette'), (1, '1-bit')]
        for i, name in enumerate(sketches):
            path = os.path.join(checkout, 'resources/sketches', name + '.json')
            if not os.path.exists(path):
                continue
            doc = json.load(open(path))
            outlines = [o['points'] if isinstance(o, dict) else o for o in doc['outlines']]
            outlines = [[p[:2] for p in o] for o in outlines]
            grid = rasterize(outlines, 96)
            self.grids.append((name, grid))
            ctype, label = kinds[i % len(kinds)]
            self.add('image', f'synthetic {name} silhouette PNG ({label})',
                     png_from_grid(grid, ctype), 'image.png')
            self.add('image', f'synthetic {name} silhouette GIF', gif_from_grid(grid),
                     'image.gif')
        self.png_seed = next(d for n, d, i in self.by_format['image'] if i == 'image.png')

    def _projects(self, checkout, inkrig, env, work):
        for path in sorted(glob_files(os.path.join(checkout, 'tests/document/data'),
                                      '.inkrig')):
            self.add('project', os.path.relpath(path, checkout), open(path, 'rb').read())
        made = os.path.join(work, 'made-projects')
        os.makedirs(made, exist_ok=True)
        sketches = os.path.join(checkout, 'resources/sketches')
        clip = os.path.join(made, 'walk12.bvh')
        with open(clip, 'wb') as f:
            f.write(bvh_keep_frames(self.walk, 12))
        jobs = [
            ('inkrig new egg.json', ['new', os.path.join(sketches, 'egg.json'), '-o',
                                     os.path.join(made, 'egg.inkrig')]),
            ('inkrig new doll.json --demo-motion',
             ['new', os.path.join(sketches, 'doll.json'), '--demo-motion', '-o',
              os.path.join(made, 'doll-demo.inkrig')]),
            ('inkrig retarget doll.json walk (12 frames)',
             ['retarget', os.path.join(sketches, 'doll.json'), clip, '-o',
              os.path.join(made, 'doll-walk.inkrig')]),
            ('inkrig new sea_star.json --mode teddy',
             ['new', os.path.join(sketches, 'sea_star.json'), '--mode', 'teddy', '-o',
              os.path.join(made, 'sea-star.inkrig')]),
        ]
        for what, args in jobs:
            proc = subprocess.run([inkrig] + args, env=env, capture_output=True, timeout=120)
            if proc.returncode != 0:
                raise SystemExit(f'campaign: making the seed project "{what}" failed with '
                                 f'{proc.returncode}: {proc.stderr.decode(errors="replace")}')
            self.add('project', what, open(args[-1], 'rb').read())


def glob_files(folder, ext):
    found = []
    for root, dirs, files in os.walk(folder):
        dirs[:] = [d for d in dirs if d not in ('node_modules', '.git', 'build')]
        for f in files:
            if f.lower().endswith(ext):
                found.append(os.path.join(root, f))
    return found


# ----------------------------------------------------------------------------------------
# Cases
# ----------------------------------------------------------------------------------------

class Case:
    def __init__(self, index, fmt, command):
        self.index = index
        self.fmt = fmt
        self.command = command
        self.id = f'{index:05d}-{fmt}-{command}'


def plan_cases(total, formats, seed):
    counts = {}
    share = sum(DEFAULT_SHARE[f] for f in formats)
    left = total
    for f in formats[:-1]:
        counts[f] = int(round(total * DEFAULT_SHARE[f] / share))
        left -= counts[f]
    counts[formats[-1]] = left
    cases = []
    index = 0
    for f in formats:
        rng = random.Random(f'{seed}/plan/{f}')
        for _ in range(counts[f]):
            cases.append(Case(index, f, pick_weighted(rng, COMMANDS[f])))
            index += 1
    return cases


class Generator:
    """Makes a case's input from its index, deterministically."""

    def __init__(self, seeds, seed):
        self.seeds = seeds
        self.seed = seed
        self._specials = {}
        self._special_builders = {
            'bvh': lambda: bvh_specials(seeds.walk),
            'outline': outline_specials,
            'svg': lambda: svg_specials(seeds.png_seed, png_bomb(40000, 40000, 0, 1)),
            'image': lambda: image_specials(seeds.png_seed),
            'project': lambda: project_specials(open(os.path.join(
                seeds.checkout, 'tests/document/data/project-v5.inkrig'), 'rb').read(),
                newest_project_version(seeds.checkout)),
        }
        self._lock = threading.Lock()

    def specials(self, fmt):
        with self._lock:
            if fmt not in self._specials:
                self._specials[fmt] = self._special_builders[fmt]()
            return self._specials[fmt]

    def make(self, case, rank):
        """rank: the case's position among its format's cases."""
        rng = random.Random(f'{self.seed}/case/{case.index}')
        fmt = case.fmt
        if rank < len(self.specials(fmt)):
            name, data = self.specials(fmt)[rank]
            input_name = INPUT_NAMES[fmt]
            if fmt == 'image':
                input_name = 'image.gif' if data.startswith(b'GIF') else \
                    'image.jpg' if data.startswith(b'\xff\xd8') else 'image.png'
            return Input(data, 'special: ' + name, input_name), 'special'
        seed_name, data, input_name = rng.choice(self.seeds.by_format[fmt])
        what = []
        edge = rng.random() < EDGE_SHARE[fmt]
        for _ in range(rng.choice([1, 1, 1, 2, 2, 3])):
            new, text = self.mutate(rng, fmt, data, input_name, edge)
            if len(new) > MAX_MUTATED_BYTES:
                # Stacked amplifications (x1000 of x1000) make files no one would test.
                what.append(f'({text}: skipped, {len(new) >> 20} MB)')
                continue
            data = new
            what.append(text)
            if len(data) > STOP_STACKING_BYTES:
                break
        kind = 'edge' if edge else 'mutated'
        return (Input(data, f'{kind} seed {seed_name}: ' + ' | '.join(what), input_name),
                seed_name)

    def mutate(self, rng, fmt, data, input_name, edge=False):
        try:
            if edge:
                return self._edge(rng, fmt, data)
            return self._mutate(rng, fmt, data, input_name)
        except (KeyError, IndexError, TypeError, ValueError, AttributeError) as e:
            # A structural change that does not fit this document: change its bytes instead.
            data, what = generic_bytes(rng, data)
            return data, f'{what} (structural change not applicable: {type(e).__name__})'

    def _mutate(self, rng, fmt, data, input_name):
        structural = rng.random() < 0.6
        if fmt == 'bvh':
            return bvh_structural(rng, data) if structural else generic_text(rng, data)
        if fmt == 'outline':
            return json_structural(rng, data, outline_targeted) if structural else \
                generic_text(rng, data)
        if fmt == 'svg':
            return svg_structural(rng, data) if structural else generic_text(rng, data)
        if fmt == 'image':
            if data.startswith(b'\x89PNG'):
                return png_structural(rng, data) if structural else generic_bytes(rng, data)
            if data.startswith(b'GIF'):
                return gif_structural(rng, data) if structural else generic_bytes(rng, data)
            return generic_bytes(rng, data)
        if fmt == 'project':
            return json_structural(rng, data, project_targeted) if structural else \
                generic_text(rng, data)
        raise ValueError(fmt)

    def _edge(self, rng, fmt, data):
        if fmt == 'bvh':
            return bvh_edge(rng, data)
        if fmt == 'outline':
            return outline_edge(rng, data)
        if fmt == 'svg':
            return svg_edge(rng, data)
        if fmt == 'image':
            return image_edge(rng, data, self.seeds)
        return project_edge(rng, data)


# ----------------------------------------------------------------------------------------
# Running
# ----------------------------------------------------------------------------------------

class Runner:
    def __init__(self, args, inkrig, env, checkout):
        self.inkrig = inkrig
        self.env = env
        self.checkout = checkout
        self.timeout = args.timeout
        self.memory = int(args.memory_gb * GB)
        self.sketch = os.path.join(checkout, 'resources/sketches/doll.json')
        self.clip = None  # set by main: a short clip for project retarget cases

    def _limits(self):
        resource.setrlimit(resource.RLIMIT_AS, (self.memory, self.memory))
        resource.setrlimit(resource.RLIMIT_CORE, (0, 0))

    def run(self, argv, cwd, tmpdir, stdout_path, stderr_path):
        env = dict(self.env)
        env['TMPDIR'] = tmpdir
        start = time.monotonic()
        with open(stdout_path, 'wb') as out, open(stderr_path, 'wb') as err:
            proc = subprocess.Popen([self.inkrig] + argv, cwd=cwd, env=env, stdout=out,
                                    stderr=err, stdin=subprocess.DEVNULL,
                                    preexec_fn=self._limits, start_new_session=True)
        timed_out = False
        status = None
        usage = None
        deadline = start + self.timeout
        delay = 0.005
        while True:
            pid, status, usage = os.wait4(proc.pid, os.WNOHANG)
            if pid:
                break
            if time.monotonic() >= deadline:
                timed_out = True
                try:
                    os.killpg(proc.pid, signal.SIGKILL)
                except ProcessLookupError:
                    pass
                pid, status, usage = os.wait4(proc.pid, 0)
                break
            time.sleep(delay)
            delay = min(delay * 2, 0.05)
        proc.returncode = 0  # reaped above; keep Popen from waiting again
        elapsed = time.monotonic() - start
        result = {'argv': argv, 'seconds': round(elapsed, 3),
                  'cpu_seconds': round(usage.ru_utime + usage.ru_stime, 3),
                  'max_rss_mb': round(usage.ru_maxrss / 1024.0, 1), 'timed_out': timed_out}
        if os.WIFSIGNALED(status):
            result['signal'] = os.WTERMSIG(status)
            result['exit'] = None
        else:
            result['signal'] = None
            result['exit'] = os.WEXITSTATUS(status)
        return result


def read_head(path, limit=64 * KB):
    try:
        with open(path, 'rb') as f:
            return f.read(limit).decode('utf-8', errors='replace')
    except OSError:
        return ''


MEMORY_WORDS = re.compile(r'bad_alloc|out of memory|cannot allocate|Cannot allocate|'
                          r'qBadAlloc|memory exhausted|std::length_error', re.I)


def classify(run, stderr, memory_limit_mb):
    """accepted / refused / crash / timeout / memory, and a detail."""
    if run['timed_out']:
        return 'timeout', (f'still running after {run["seconds"]:.1f} s (killed; '
                           f'{run["cpu_seconds"]:.1f} s of CPU by then)')
    if run['signal'] is not None:
        sig = run['signal']
        name = signal.Signals(sig).name if sig in signal.Signals._value2member_map_ else str(sig)
        if MEMORY_WORDS.search(stderr) or run['max_rss_mb'] > 0.9 * memory_limit_mb or \
                sig == signal.SIGKILL:
            return 'memory', f'killed by {name} ({run["max_rss_mb"]:.0f} MB peak)'
        return 'crash', f'killed by {name}'
    code = run['exit']
    if code == 0:
        return 'accepted', ''
    if code in (1, 2):
        if not stderr.strip():
            return 'invalid', f'exit {code} with nothing on stderr'
        if MEMORY_WORDS.search(stderr) and 'too large' not in stderr:
            return 'memory', f'exit {code}: ' + first_line(stderr)
        return 'refused', first_line(stderr)
    return 'crash', f'exit code {code}: ' + first_line(stderr)


def first_line(text):
    for line in text.splitlines():
        if line.startswith('inkrig') and 'warning:' not in line:
            return line.strip()[:300]
    for line in text.splitlines():
        if line.strip() and 'warning:' not in line:
            return line.strip()[:300]
    return text.strip().splitlines()[0][:300] if text.strip() else ''


def check_obj(path):
    vertices = 0
    faces = 0
    with open(path, 'rb') as f:
        for raw in f:
            if raw.startswith(b'v '):
                values = raw.split()[1:]
                for v in values:
                    if not math.isfinite(float(v)):
                        return f'vertex {vertices + 1} is not finite: {raw[:80]!r}'
                vertices += 1
            elif raw.startswith(b'vn '):
                for v in raw.split()[1:]:
                    if not math.isfinite(float(v)):
                        return f'a normal is not finite: {raw[:80]!r}'
            elif raw.startswith(b'f '):
                for part in raw.split()[1:]:
                    index = int(part.split(b'/')[0])
                    if index == 0 or abs(index) > vertices:
                        return f'face {faces + 1} refers to vertex {index} of {vertices}'
                faces += 1
    if faces == 0:
        return 'no faces'
    return None


def check_stl(path):
    data = open(path, 'rb').read()
    if len(data) < 84:
        return 'shorter than an STL header'
    n = struct.unpack('<I', data[80:84])[0]
    if len(data) != 84 + 50 * n:
        return f'{len(data)} bytes for {n} triangles'
    if n == 0:
        return 'no triangles'
    for i in range(n):
        values = struct.unpack_from('<12f', data, 84 + 50 * i)
        if not all(math.isfinite(v) for v in values):
            return f'triangle {i} is not finite'
    return None


OUTPUT_EXT = {'glb': '.glb', 'obj': '.obj', 'stl': '.stl', 'inkrig': '.inkrig'}


def command_argv(case, runner, input_path, out_path):
    kind, _, ext = case.command.partition('-')
    if kind == 'retarget':
        if case.fmt == 'project':
            return ['retarget', input_path, runner.clip, '-o', out_path]
        return ['retarget', runner.sketch, input_path, '-o', out_path]
    if kind in ('mesh', 'rig', 'new', 'export'):
        return [kind, input_path, '-o', out_path]
    if kind == 'info':
        return ['info', input_path]
    raise ValueError(case.command)


def output_name(case):
    _, _, ext = case.command.partition('-')
    return ('out' + OUTPUT_EXT[ext]) if ext else None


SENTINEL = b'sentinel: a file that was here before the run\n'


def run_case(case, rank, generator, runner, work, memory_mb):
    made, seed_name = generator.make(case, rank)
    case_dir = os.path.join(work, 'cases', case.id)
    shutil.rmtree(case_dir, ignore_errors=True)
    in_dir = os.path.join(case_dir, 'in')
    out_dir = os.path.join(case_dir, 'out')
    tmp_dir = os.path.join(case_dir, 'tmp')
    for d in (in_dir, out_dir, tmp_dir):
        os.makedirs(d)
    input_path = os.path.join(in_dir, made.name)
    with open(input_path, 'wb') as f:
        f.write(made.data)
    if case.fmt == 'svg' and b'image.png' in made.data:
        # A relative <image> must not be read: give it something to find.
        with open(os.path.join(in_dir, 'image.png'), 'wb') as f:
            f.write(generator.seeds.png_seed)
    out_name = output_name(case)
    out_path = os.path.join(out_dir, out_name) if out_name else None
    rng = random.Random(f'{generator.seed}/sentinel/{case.index}')
    sentinel = out_path is not None and rng.random() < 0.25
    if sentinel:
        with open(out_path, 'wb') as f:
            f.write(SENTINEL)
    argv = command_argv(case, runner, input_path, out_path)
    run = runner.run(argv, out_dir, tmp_dir, os.path.join(case_dir, 'stdout.txt'),
                     os.path.join(case_dir, 'stderr.txt'))
    stderr = read_head(os.path.join(case_dir, 'stderr.txt'))
    outcome, detail = classify(run, stderr, memory_mb)
    if outcome == 'accepted' and '[refuse]' in made.what:
        outcome = 'invalid'
        detail = 'accepted, but the input is past a bound or malformed and must be refused'
    result = {'id': case.id, 'index': case.index, 'format': case.fmt,
              'command': case.command, 'what': made.what[:600], 'seed': seed_name,
              'input_bytes': len(made.data), 'input': made.name, 'run': run,
              'outcome': outcome, 'detail': detail, 'sentinel': sentinel, 'checks': [],
              'glb': [], 'dir': case_dir}
    if outcome == 'refused' and run['exit'] == 2 and 'too large' in stderr and \
            'memory' in stderr:
        result['oom_refused'] = True
    problems = []
    leftovers = os.listdir(tmp_dir)
    if leftovers:
        problems.append(f'left in TMPDIR: {leftovers[:5]}')
    present = sorted(os.listdir(out_dir))
    if outcome == 'accepted':
        if out_path:
            allowed = {out_name}
            if sentinel and out_name.endswith('.inkrig'):
                # Saving over a project keeps the old one as <name>.bak (README).
                allowed.add(out_name + '.bak')
                bak = out_path + '.bak'
                if not os.path.exists(bak) or open(bak, 'rb').read() != SENTINEL:
                    problems.append('saved over a project without keeping the old one as .bak')
            extra = [p for p in present if p not in allowed]
            if extra:
                problems.append(f'left beside the output: {extra[:5]}')
            if not os.path.exists(out_path) or os.path.getsize(out_path) == 0:
                problems.append('exit 0 but no output file')
            elif sentinel and open(out_path, 'rb').read(len(SENTINEL) + 1) == SENTINEL:
                problems.append('exit 0 but the old file is still there')
            else:
                problems += check_output(case, result, out_path, runner, case_dir)
    elif outcome in ('refused', 'invalid', 'memory', 'crash', 'timeout'):
        if out_path:
            if sentinel:
                if present != [out_name] or open(out_path, 'rb').read() != SENTINEL:
                    problems.append(f'the refusal touched the existing output: {present}')
            elif present:
                problems.append(f'the refusal left {present[:5]}')
        elif present:
            problems.append(f'the refusal left {present[:5]}')
    if problems and outcome in ('accepted', 'refused'):
        result['outcome'] = 'invalid'
        result['detail'] = '; '.join(problems)
    elif problems:
        result['detail'] += ' (also: ' + '; '.join(problems) + ')'
    return result


def check_output(case, result, out_path, runner, case_dir):
    problems = []
    if out_path.endswith('.glb'):
        result['glb'].append(out_path)
    elif out_path.endswith('.obj'):
        try:
            problem = check_obj(out_path)
        except (ValueError, OSError) as e:
            problem = f'unreadable OBJ: {e}'
        if problem:
            problems.append('OBJ: ' + problem)
        result['checks'].append('obj parsed')
    elif out_path.endswith('.stl'):
        problem = check_stl(out_path)
        if problem:
            problems.append('STL: ' + problem)
        result['checks'].append('stl parsed')
    elif out_path.endswith('.inkrig'):
        # The saved project must load again, and export again.
        reload_dir = os.path.join(case_dir, 'reload')
        reload_tmp = os.path.join(case_dir, 'reload-tmp')
        os.makedirs(reload_dir)
        os.makedirs(reload_tmp)
        info = runner.run(['info', out_path], reload_dir, reload_tmp,
                          os.path.join(case_dir, 'info-stdout.txt'),
                          os.path.join(case_dir, 'info-stderr.txt'))
        result['reload_info'] = info
        stderr = read_head(os.path.join(case_dir, 'info-stderr.txt'))
        outcome, detail = classify(info, stderr, runner.memory / (1024 * 1024))
        result['checks'].append('reloaded with info')
        if outcome != 'accepted':
            problems.append(f'the written project does not reload: info {outcome} '
                            f'({detail or first_line(stderr)})')
            return problems
        again = os.path.join(reload_dir, 'again.glb')
        export = runner.run(['export', out_path, '-o', again], reload_dir, reload_tmp,
                            os.path.join(case_dir, 'export-stdout.txt'),
                            os.path.join(case_dir, 'export-stderr.txt'))
        result['reload_export'] = export
        stderr = read_head(os.path.join(case_dir, 'export-stderr.txt'))
        outcome, detail = classify(export, stderr, runner.memory / (1024 * 1024))
        result['checks'].append('exported again')
        if outcome != 'accepted':
            problems.append(f'the written project does not export: {outcome} '
                            f'({detail or first_line(stderr)})')
        elif os.path.exists(again):
            result['glb'].append(again)
    return problems


def validate_batch(node, validator, paths, timeout):
    """{path: (errors, first lines of the report)}"""
    results = {}
    proc = subprocess.run([node, validator] + paths, capture_output=True, timeout=timeout)
    current = None
    for line in proc.stdout.decode(errors='replace').splitlines():
        m = re.match(r'^(\S.*?): (\d+) errors, ', line)
        c = re.match(r'^(\S.*?): cannot validate: (.*)$', line)
        if m and m.group(1) in paths:
            current = m.group(1)
            results[current] = [int(m.group(2)), []]
        elif c and c.group(1) in paths:
            current = c.group(1)
            results[current] = [1, ['cannot validate: ' + c.group(2)]]
        elif current and line.startswith('  error'):
            if len(results[current][1]) < 5:
                results[current][1].append(line.strip())
    for p in paths:
        if p not in results:
            results[p] = [1, [f'no report from the validator (exit {proc.returncode}): ' +
                              proc.stderr.decode(errors='replace')[:200]]]
    return results


# ----------------------------------------------------------------------------------------
# Reporting
# ----------------------------------------------------------------------------------------

COLUMNS = ['cases', 'accepted', 'refused', 'refused exit 1', 'crash', 'timeout', 'memory',
           'invalid output']
FAILURES = ('crash', 'timeout', 'memory', 'invalid')


def table(results):
    rows = collections.OrderedDict()
    for f in FORMATS:
        for cmd, _ in COMMANDS[f]:
            rows[(f, cmd)] = collections.Counter()
    total = collections.Counter()
    for r in results:
        counter = rows.setdefault((r['format'], r['command']), collections.Counter())
        for c in (counter, total):
            c['cases'] += 1
            key = {'invalid': 'invalid output'}.get(r['outcome'], r['outcome'])
            c[key] += 1
            if r['outcome'] == 'refused' and r['run']['exit'] == 1:
                c['refused exit 1'] += 1
            if r.get('oom_refused'):
                c['oom'] += 1
            c['glb validated'] += r.get('glb_validated', 0)
    lines = ['| format | command | ' + ' | '.join(COLUMNS) + ' | glb validated |',
             '|' + '---|' * (len(COLUMNS) + 3)]
    for (f, cmd), c in rows.items():
        if c['cases']:
            lines.append(f'| {f} | {cmd} | ' + ' | '.join(str(c[k]) for k in COLUMNS) +
                         f' | {c["glb validated"]} |')
    per_format = collections.OrderedDict((f, collections.Counter()) for f in FORMATS)
    for (f, cmd), c in rows.items():
        per_format[f].update(c)
    for f, c in per_format.items():
        if c['cases']:
            lines.append(f'| **{f}** | all | ' + ' | '.join(str(c[k]) for k in COLUMNS) +
                         f' | {c["glb validated"]} |')
    lines.append('| **total** | | ' + ' | '.join(f'**{total[k]}**' for k in COLUMNS) +
                 f' | {total["glb validated"]} |')
    kinds = collections.OrderedDict((k, collections.Counter()) for k in
                                    ('special', 'mutated', 'edge'))
    for r in results:
        kind = r['what'].split(' ', 1)[0].rstrip(':')
        c = kinds.setdefault(kind, collections.Counter())
        c['cases'] += 1
        c[{'invalid': 'invalid output'}.get(r['outcome'], r['outcome'])] += 1
    lines += ['', '| kind of case | ' + ' | '.join(k for k in COLUMNS if k != 'refused exit 1')
              + ' |', '|' + '---|' * len(COLUMNS)]
    for kind, c in kinds.items():
        if c['cases']:
            lines.append(f'| {kind} | ' + ' | '.join(str(c[k]) for k in COLUMNS
                                                     if k != 'refused exit 1') + ' |')
    return '\n'.join(lines), total


def reproducer(r, inkrig, plugin_path, saved_input, memory, work, dest):
    argv = list(r['run']['argv'])
    original = os.path.join(r['dir'], 'in', r['input'])
    out = None
    for i, a in enumerate(argv):
        if a == original:
            argv[i] = saved_input
        elif a.startswith(work + os.sep) and os.path.isfile(a) and argv[i - 1] != '-o':
            # another input the campaign made (the clip of a project retarget)
            copy_to = os.path.join(dest, os.path.basename(a))
            shutil.copy(a, copy_to)
            argv[i] = copy_to
        if i > 0 and argv[i - 1] == '-o':
            out = '/tmp/inkrig-repro-' + r['id'] + os.path.splitext(a)[1]
            argv[i] = out
    line = (f'INKRIG_PLUGIN_PATH={shlex.quote(plugin_path)} timeout -s KILL 20 '
            f'prlimit --as={memory} {shlex.quote(inkrig)} ' + ' '.join(shlex.quote(a)
                                                                      for a in argv))
    if r['outcome'] == 'invalid' and out and out.endswith('.inkrig'):
        line += f'; {shlex.quote(inkrig)} info {shlex.quote(out)}'
    elif r['outcome'] == 'invalid' and out and out.endswith('.glb'):
        line += f'; node tools/gltf-validator/validate.js {shlex.quote(out)}'
    return line


def save_failure(r, out_root, inkrig, plugin_path, memory, work):
    dest = os.path.join(out_root, r['id'] + '-' + r['outcome'])
    shutil.rmtree(dest, ignore_errors=True)
    os.makedirs(dest)
    saved = os.path.join(dest, r['input'])
    shutil.copy(os.path.join(r['dir'], 'in', r['input']), saved)
    for name in os.listdir(r['dir']):
        if name.endswith('.txt'):
            shutil.copy(os.path.join(r['dir'], name), os.path.join(dest, name))
    for sub in ('out', 'reload'):
        folder = os.path.join(r['dir'], sub)
        for name in os.listdir(folder) if os.path.isdir(folder) else []:
            path = os.path.join(folder, name)
            if os.path.isfile(path) and os.path.getsize(path) <= 64 * 1024 * 1024:
                shutil.copy(path, os.path.join(dest, sub + '-' + name))
    repro = reproducer(r, inkrig, plugin_path, saved, memory, work, dest)
    with open(os.path.join(dest, 'repro.sh'), 'w') as f:
        f.write('#!/bin/sh\n' + repro + '\n')
    summary = {k: v for k, v in r.items() if k != 'dir'}
    with open(os.path.join(dest, 'case.json'), 'w') as f:
        json.dump(summary, f, indent=1)
    return repro


# ----------------------------------------------------------------------------------------
# Main
# ----------------------------------------------------------------------------------------

def main():
    here = os.path.dirname(os.path.abspath(__file__))
    default_checkout = os.path.dirname(os.path.dirname(here))
    parser = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    parser.add_argument('--checkout', default=default_checkout,
                        help='the Inkrig checkout whose seeds and validator are used')
    parser.add_argument('--inkrig', help='the inkrig binary (default: '
                        'CHECKOUT/build/app/cli/inkrig)')
    parser.add_argument('--plugin-path', help='INKRIG_PLUGIN_PATH for the runs (default: '
                        'the folder of --inkrig if it holds a plugin, else CHECKOUT/build/plugins)')
    parser.add_argument('--shared-data', default=None,
                        help='read-only real-world seeds (shapes/, bvh/); default: '
                        'CHECKOUT/../shared/data if present')
    parser.add_argument('--seed', type=int, default=17)
    parser.add_argument('--cases', type=int, default=2500, help='total number of cases')
    parser.add_argument('--formats', default=','.join(FORMATS))
    parser.add_argument('--only', default='', help='comma-separated case indices to run')
    parser.add_argument('--workers', type=int, default=2)
    parser.add_argument('--timeout', type=float, default=20.0, help='seconds per run')
    parser.add_argument('--memory-gb', type=float, default=8.0, help='RLIMIT_AS per run')
    parser.add_argument('--out', default='/tmp/campaign-failures',
                        help='where failing cases are written')
    parser.add_argument('--work', default=None, help='scratch folder (default: a temp dir)')
    parser.add_argument('--node', default=shutil.which('node') or 'node')
    parser.add_argument('--validate-batch', type=int, default=40)
    parser.add_argument('--keep', action='store_true', help='keep every case folder')
    parser.add_argument('--dry-run', action='store_true',
                        help='only make the inputs and list them (no runs)')
    args = parser.parse_args()

    checkout = os.path.abspath(args.checkout)
    inkrig = os.path.abspath(args.inkrig or os.path.join(checkout, 'build/app/cli/inkrig'))
    if not os.access(inkrig, os.X_OK):
        parser.error(f'no inkrig binary at {inkrig}')
    plugin_path = args.plugin_path
    if not plugin_path:
        folder = os.path.dirname(inkrig)
        plugin_path = folder if any(f.endswith('.so') for f in os.listdir(folder)) else \
            os.path.join(checkout, 'build/plugins')
    shared = args.shared_data
    if shared is None:
        candidate = os.path.join(os.path.dirname(checkout), 'shared/data')
        shared = candidate if os.path.isdir(candidate) else None
    validator = os.path.join(checkout, 'tools/gltf-validator/validate.js')
    if not os.path.isdir(os.path.join(checkout, 'tools/gltf-validator/node_modules')):
        parser.error('the validator has no node_modules: run npm ci in '
                     + os.path.join(checkout, 'tools/gltf-validator'))
    formats = [f for f in args.formats.split(',') if f]
    for f in formats:
        if f not in FORMATS:
            parser.error(f'unknown format {f}')

    work = os.path.abspath(args.work or tempfile.mkdtemp(prefix='inkrig-campaign-'))
    os.makedirs(os.path.join(work, 'cases'), exist_ok=True)
    runtime = os.path.join(work, 'runtime')
    os.makedirs(runtime, mode=0o700, exist_ok=True)
    env = {k: v for k, v in os.environ.items() if not k.startswith(('ASAN_', 'UBSAN_',
                                                                     'LSAN_', 'QT_'))}
    env.update({'INKRIG_PLUGIN_PATH': plugin_path, 'QT_QPA_PLATFORM': 'offscreen',
                'XDG_RUNTIME_DIR': runtime, 'LC_ALL': 'C.UTF-8'})

    started = time.monotonic()
    # The binary must retarget before anything else: the plugin must be found.
    smoke = subprocess.run([inkrig, 'retarget', os.path.join(checkout,
                                                             'resources/sketches/doll.json'),
                            os.path.join(checkout, 'resources/motions/jump.bvh'), '-o',
                            os.path.join(work, 'smoke.glb')], env=env, capture_output=True,
                           timeout=120)
    if smoke.returncode != 0:
        raise SystemExit('campaign: inkrig retarget does not work with INKRIG_PLUGIN_PATH=' +
                         plugin_path + ': ' + smoke.stderr.decode(errors='replace'))
    seeds = Seeds(checkout, shared, inkrig, env, work)
    runner = Runner(args, inkrig, env, checkout)
    runner.clip = os.path.join(work, 'made-projects', 'walk12.bvh')
    generator = Generator(seeds, args.seed)
    cases = plan_cases(args.cases, formats, args.seed)
    ranks = {}
    counters = collections.Counter()
    for c in cases:
        ranks[c.index] = counters[c.fmt]
        counters[c.fmt] += 1
    if args.only:
        wanted = {int(x) for x in args.only.split(',')}
        cases = [c for c in cases if c.index in wanted]
    print(f'campaign: {len(cases)} cases ({", ".join(f"{f} {counters[f]}" for f in formats)}), '
          f'seed {args.seed}, {args.workers} workers, {args.timeout:g} s and '
          f'{args.memory_gb:g} GB each', flush=True)
    print('seeds: ' + ', '.join(f'{f} {len(seeds.by_format[f])}' for f in formats) +
          f'; inkrig {inkrig}, plugins {plugin_path}; work {work}', flush=True)

    if args.dry_run:
        for c in cases:
            made, _ = generator.make(c, ranks[c.index])
            print(f'{c.id} {len(made.data)} bytes {made.name}: {made.what[:160]}')
        return 0
    os.makedirs(args.out, exist_ok=True)
    if not args.only:
        for name in os.listdir(args.out):
            if re.match(r'^\d{5}-', name):
                shutil.rmtree(os.path.join(args.out, name), ignore_errors=True)
    memory_mb = args.memory_gb * 1024
    results = []
    pending_glb = []  # (result, path)
    waiting = {}      # id -> result waiting for validation
    queue = collections.deque(cases)
    inflight = {}
    log = open(os.path.join(work, 'results.jsonl'), 'w')
    failures = []

    def finish(r):
        r['glb_validated'] = len(r['glb'])
        failed = r['outcome'] in FAILURES
        if failed:
            r['reproducer'] = save_failure(r, args.out, inkrig, plugin_path,
                                           int(args.memory_gb * GB), work)
            failures.append(r)
            print(f'  FAIL {r["id"]}: {r["outcome"]}: {r["detail"][:200]}\n'
                  f'       {r["what"][:200]}', flush=True)
        log.write(json.dumps({k: v for k, v in r.items() if k != 'dir'}) + '\n')
        log.flush()
        results.append(r)
        if not args.keep:
            shutil.rmtree(r['dir'], ignore_errors=True)
        done = len(results)
        if done % 100 == 0:
            print(f'  {done}/{len(cases)} done in {time.monotonic() - started:.0f} s',
                  flush=True)

    with concurrent.futures.ThreadPoolExecutor(max_workers=args.workers) as pool:
        while queue or inflight or pending_glb:
            while len(inflight) < args.workers + 1:
                cases_inflight = sum(1 for v in inflight.values() if v[0] == 'case')
                if pending_glb and (len(pending_glb) >= args.validate_batch or
                                    (not queue and cases_inflight == 0)):
                    batch = pending_glb[:args.validate_batch]
                    del pending_glb[:args.validate_batch]
                    fut = pool.submit(validate_batch, args.node, validator,
                                      [p for _, p in batch], 1800)
                    inflight[fut] = ('validate', batch)
                elif queue:
                    c = queue.popleft()
                    fut = pool.submit(run_case, c, ranks[c.index], generator, runner, work,
                                      memory_mb)
                    inflight[fut] = ('case', c)
                else:
                    break
            if not inflight:
                break
            done, _ = concurrent.futures.wait(inflight, return_when='FIRST_COMPLETED')
            for fut in done:
                kind, payload = inflight.pop(fut)
                if kind == 'case':
                    try:
                        r = fut.result()
                    except Exception as e:  # a bug in this script: say so, go on
                        raise SystemExit(f'campaign: case {payload.id} failed in the '
                                         f'script: {e!r}')
                    if r['glb']:
                        waiting[r['id']] = r
                        r['_left'] = len(r['glb'])
                        pending_glb.extend((r, p) for p in r['glb'])
                    else:
                        finish(r)
                else:
                    try:
                        report = fut.result()
                    except subprocess.TimeoutExpired:
                        report = {p: [1, ['the validator timed out']] for _, p in payload}
                    for r, p in payload:
                        errors, lines = report[p]
                        if errors:
                            if r['outcome'] in ('accepted', 'refused'):
                                r['outcome'] = 'invalid'
                                r['detail'] = ''
                            r['detail'] += (f'{os.path.basename(p)}: {errors} validator '
                                            f'errors: ' + ' / '.join(lines[:3]))
                        r['_left'] -= 1
                        if r['_left'] == 0:
                            del r['_left']
                            waiting.pop(r['id'], None)
                            finish(r)
    log.close()
    wall = time.monotonic() - started
    text, total = table(results)
    print()
    print(text)
    print()
    slow = sorted(results, key=lambda r: -r['run']['seconds'])[:8]
    print('slowest runs: ' + '; '.join(f'{r["id"]} {r["run"]["seconds"]:.1f} s wall, '
                                       f'{r["run"]["cpu_seconds"]:.1f} s CPU ({r["outcome"]})'
                                       for r in slow))
    try:
        print('load average at the end: %.2f %.2f %.2f' % os.getloadavg())
    except OSError:
        pass
    big = sorted(results, key=lambda r: -r['run']['max_rss_mb'])[:8]
    print('largest peak memory: ' + '; '.join(f'{r["id"]} {r["run"]["max_rss_mb"]:.0f} MB '
                                              f'({r["outcome"]})' for r in big))
    oom = [r for r in results if r.get('oom_refused')]
    if oom:
        print(f'refused because memory ran out under the cap (exit 2 "too large"): '
              + ', '.join(r['id'] for r in oom))
    exit1 = [r for r in results if r['outcome'] == 'refused' and r['run']['exit'] == 1]
    if exit1:
        print('refused with exit 1 (the code for write failures): ' +
              '; '.join(f'{r["id"]}: {r["detail"][:120]}' for r in exit1[:20]))
    glb = sum(r.get('glb_validated', 0) for r in results)
    print(f'validated {glb} glb files; wall time {wall:.0f} s; results in '
          f'{os.path.join(work, "results.jsonl")}')
    with open(os.path.join(args.out, 'table.md'), 'w') as f:
        f.write(text + '\n')
    with open(os.path.join(args.out, 'failures.txt'), 'w') as f:
        for r in failures:
            f.write(f'{r["id"]} {r["outcome"]}: {r["detail"]}\n  {r["what"]}\n  '
                    f'{r["reproducer"]}\n')
    if failures:
        print(f'{len(failures)} failing cases, each with a reproducer, in {args.out}')
        return 1
    print('no crash, timeout, memory failure or invalid output')
    return 0


if __name__ == '__main__':
    sys.exit(main())
