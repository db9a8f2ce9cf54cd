#!/usr/bin/python3
"""The testbed must catch a scheme that has lost its order: the quick set of the 2D
sound wave, run with first-order Godunov reconstruction (--set
fluid.reconstruction=godunov) where the problem asks for order >= 1.8, must make
verify.py exit 1, mark the problem FAIL in report.md and in report.html, and name the
failed acceptance on stderr; the observed order must be that of a first-order scheme
(below 1.3: first order plus the coarse-grid scatter seen in the shock-tube fits).

Usage: check_verify_degraded.py SOURCE_DIR BUILD_DIR WORK_DIR
"""
import html.parser
import os
import re
import struct
import shutil
import subprocess
import sys

src, build, work = sys.argv[1:4]
shutil.rmtree(work, ignore_errors=True)
cmd = ["/usr/bin/python3", os.path.join(src, "convergence", "verify.py"), "--quick", "--jobs", "1",
       "--only", "sound-2d", "--build", build, "--out", work, "--set", "fluid.reconstruction=godunov"]
p = subprocess.run(cmd, capture_output=True, text=True)
print(p.stderr)
assert p.returncode == 1, f"verify.py exit status {p.returncode}, expected 1 (an acceptance failed)"
assert "FAIL sound-2d" in p.stderr and "least-squares order ≥ 1.8" in p.stderr, "stderr does not name the failure"
md = open(os.path.join(work, "report.md")).read()
page = open(os.path.join(work, "report.html")).read()
assert "Verdict: **FAIL**" in md and "fluid.reconstruction=godunov" in md, "report.md does not show the failure"
assert 'class="FAIL"' in page, "report.html does not show the failure"
m = re.search(r"\| density \| L1 \| least-squares order ≥ 1\.8 \| ([0-9.]+) \| FAIL \|", md)
assert m, "report.md has no failed density order row"
assert float(m.group(1)) < 1.3, f"observed order {m.group(1)} is not that of a first-order scheme"


# The page is well-formed HTML (every opened element closed, in order) and every figure
# it shows is a PNG file (signature and a non-empty IHDR size).
class Checker(html.parser.HTMLParser):
    VOID = {"meta", "img", "br", "hr", "link"}

    def __init__(self):
        super().__init__()
        self.stack, self.images = [], []

    def handle_starttag(self, tag, attrs):
        if tag == "img":
            self.images.append(dict(attrs)["src"])
        elif tag not in self.VOID:
            self.stack.append(tag)

    def handle_endtag(self, tag):
        assert self.stack and self.stack[-1] == tag, f"report.html: </{tag}> closes <{self.stack[-1:]}>"
        self.stack.pop()


c = Checker()
c.feed(page)
assert not c.stack, f"report.html: unclosed elements {c.stack}"
assert len(c.images) == 3, f"report.html shows {len(c.images)} figures, expected 3 for one problem"
for src in c.images:
    with open(os.path.join(work, src), "rb") as f:
        head = f.read(24)
    assert head[:8] == b"\x89PNG\r\n\x1a\n", f"{src} is not a PNG"
    w, h = struct.unpack(">II", head[16:24])
    assert w > 100 and h > 100, f"{src}: {w}x{h} pixels"
print(f"degraded scheme caught: observed L1 order {m.group(1)}")
