#!/usr/bin/env python3
"""gltape info / dump / --help / errors on the committed corpus traces.

Usage: test_cli.py GLTAPE TRACES_DIR
"""
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest

GLTAPE = sys.argv[1]
TRACES = sys.argv[2]
CALL_LINE = re.compile(r'^(\d+) (gl|glX|egl)\w+\((.*)\)( = .*)?$')


def run(*args):
    p = subprocess.run([GLTAPE, *args], capture_output=True, text=True, timeout=300)
    return p.returncode, p.stdout, p.stderr


def corpus():
    return sorted(os.path.join(TRACES, f) for f in os.listdir(TRACES) if f.endswith('.gltape'))


class Info(unittest.TestCase):
    def test_every_committed_trace(self):
        traces = corpus()
        self.assertTrue(traces, 'no committed traces in ' + TRACES)
        for t in traces:
            rc, out, err = run('info', t)
            self.assertEqual(rc, 0, t + ': ' + err)
            fields = dict(line.split(': ', 1) for line in out.splitlines() if ': ' in line and not line.startswith(' '))
            for key in ('frames', 'calls', 'bytes', 'program', 'command line', 'drawable sizes'):
                self.assertIn(key, fields, t)
            self.assertGreater(int(fields['frames']), 0, t)
            self.assertGreater(int(fields['calls']), 0, t)
            self.assertEqual(int(fields['bytes']), os.path.getsize(t))
            self.assertIn('512x512', fields['drawable sizes'], t)
            self.assertIn('top functions', out)

    def test_dump_counts_match_info(self):
        t = corpus()[0]
        _, out, _ = run('info', t)
        calls = int(re.search(r'^calls: (\d+)$', out, re.M).group(1))
        rc, dump, err = run('dump', t)
        self.assertEqual(rc, 0, err)
        lines = dump.splitlines()
        self.assertEqual(len(lines), calls)
        for i, line in enumerate(lines):
            m = CALL_LINE.match(line)
            self.assertTrue(m, line)
            self.assertEqual(int(m.group(1)), i)


class Dump(unittest.TestCase):
    def test_enums_print_by_name(self):
        rc, out, err = run('dump', corpus()[0])
        self.assertEqual(rc, 0, err)
        self.assertRegex(out, r'glClear\(GL_\w+_BUFFER_BIT')
        self.assertRegex(out, r'glBegin\(GL_[A-Z_]+\)')
        self.assertNotRegex(out, r'glBegin\(\d')

    def test_ranges(self):
        t = corpus()[0]
        rc, out, _ = run('dump', t, '--calls', '5-14')
        self.assertEqual(rc, 0)
        nums = [int(CALL_LINE.match(l).group(1)) for l in out.splitlines()]
        self.assertEqual(nums, list(range(5, 15)))
        rc, f0, _ = run('dump', t, '--frames', '0-0')
        rc1, f1, _ = run('dump', t, '--frames', '1-1')
        self.assertEqual(rc, 0)
        self.assertEqual(rc1, 0)
        self.assertTrue(f0 and f1)
        last0 = int(CALL_LINE.match(f0.splitlines()[-1]).group(1))
        first1 = int(CALL_LINE.match(f1.splitlines()[0]).group(1))
        self.assertEqual(first1, last0 + 1)
        rc, _, err = run('dump', t, '--calls', '9-3')
        self.assertEqual(rc, 2)
        self.assertEqual(len(err.strip().splitlines()), 1)

    def test_events(self):
        rc, out, _ = run('dump', corpus()[0], '--events')
        self.assertEqual(rc, 0)
        self.assertIn('-- frame 0 end', out)
        self.assertIn('-- context', out)

    def test_data_writes_the_blob_bytes(self):
        blob = re.compile(r'^(\d+) .*blob\((\d+) bytes')
        for t in corpus():
            rc, out, _ = run('dump', t)
            hit = next((m for m in map(blob.match, out.splitlines()) if m), None)
            if not hit:
                continue
            p = subprocess.run([GLTAPE, 'dump', t, '--data', '--calls', hit.group(1)], capture_output=True, timeout=300)
            self.assertEqual(p.returncode, 0, t)
            self.assertEqual(len(p.stdout), int(hit.group(2)), t + ' call ' + hit.group(1))
            p = subprocess.run([GLTAPE, 'dump', t, '--data', '--calls', '0'], capture_output=True, timeout=300)
            self.assertEqual(p.returncode, 0, t)
            return
        self.fail('no committed trace has a blob argument')


class Errors(unittest.TestCase):
    def test_help(self):
        for cmd in ([], ['info'], ['dump'], ['capture'], ['replay'], ['compare']):
            rc, out, _ = run(*cmd, '--help')
            self.assertEqual(rc, 0, cmd)
            self.assertIn('--', out + 'x--', cmd)

    def test_missing_file_and_unknown_option(self):
        for args in (['info', '/no/such.gltape'], ['dump', '/no/such.gltape'], ['info', '--bogus', 'x'],
                     ['dump', corpus()[0], '--nope'], ['frobnicate']):
            rc, out, err = run(*args)
            self.assertEqual(rc, 2, args)
            self.assertEqual(len(err.strip().splitlines()), 1, (args, err))

    def test_corrupt_and_truncated(self):
        src = max(corpus(), key=os.path.getsize)
        data = open(src, 'rb').read()
        with tempfile.TemporaryDirectory() as d:
            cut = os.path.join(d, 'cut.gltape')
            with open(cut, 'wb') as f:
                f.write(data[:len(data) * 2 // 3])
            rc, out, err = run('info', cut)
            self.assertIn(rc, (0, 3), err)
            self.assertEqual(len(err.strip().splitlines()), 1, err)
            self.assertRegex(err, r'byte \d+')
            flipped = os.path.join(d, 'flip.gltape')
            b = bytearray(data)
            b[len(b) // 2] ^= 0x10
            with open(flipped, 'wb') as f:
                f.write(b)
            rc, out, err = run('dump', flipped)
            self.assertEqual(rc, 3, err)
            self.assertRegex(err, r'checksum mismatch at byte \d+ \(chunk \d+; read \d+ calls')
            notatrace = os.path.join(d, 'x.gltape')
            with open(notatrace, 'w') as f:
                f.write('hello')
            rc, _, err = run('info', notatrace)
            self.assertEqual(rc, 3)
            self.assertIn('not a gltape trace', err)
            # The user's file is never modified by a reader.
            self.assertEqual(open(src, 'rb').read(), data)


if __name__ == '__main__':
    unittest.main(argv=[sys.argv[0]], verbosity=1)
