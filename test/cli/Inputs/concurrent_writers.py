"""Many `rigc compile -o SHARED` at once: each must succeed and leave a whole file.

    python3 concurrent_writers.py RIGC DIR

Writes 12 rigs of different sizes (rig k assigns k+1 plugs), compiles each alone to a
reference .rigb, then runs all 12 compiles to one -o at the same time, 4 rounds, while
another thread reads the shared file as fast as it can. Every compile must exit 0 (with the
old fixed temporary name one of them failed with "No such file"), every read must be one of
the 12 references byte for byte (never a partial or mixed file), the final file too, and no
temporary file may be left in DIR. Prints a summary line; exits 1 on the first violation.
"""
import os
import subprocess
import sys
import threading

rigc, work = sys.argv[1], sys.argv[2]
os.makedirs(work, exist_ok=True)
writers = 12
references = set()
for k in range(writers):
    src = os.path.join(work, "rig%d.expr" % k)
    with open(src, "w") as f:
        for j in range(k + 1):
            f.write("N%d.tx = B.ty * %d + %d;\n" % (j, k + 2, j))
    ref = os.path.join(work, "rig%d.rigb" % k)
    subprocess.run([rigc, "compile", src, "-o", ref], check=True)
    with open(ref, "rb") as f:
        references.add(f.read())
assert len(references) == writers, "the rigs must compile to different files"

shared = os.path.join(work, "out", "shared.rigb")
os.makedirs(os.path.dirname(shared), exist_ok=True)
done = threading.Event()
bad_reads = []
reads = [0]


def reader():
    while not done.is_set():
        try:
            with open(shared, "rb") as f:
                data = f.read()
        except FileNotFoundError:
            continue
        reads[0] += 1
        if data not in references:
            bad_reads.append(len(data))


thread = threading.Thread(target=reader)
thread.start()
failures = []
for round in range(4):
    procs = [subprocess.Popen([rigc, "compile", os.path.join(work, "rig%d.expr" % k), "-o", shared],
                              stderr=subprocess.PIPE) for k in range(writers)]
    for p in procs:
        _, err = p.communicate()
        if p.returncode != 0:
            failures.append(err.decode(errors="replace").strip())
done.set()
thread.join()

if failures:
    sys.exit("a concurrent compile failed: %s" % failures[0])
if bad_reads:
    sys.exit("%d reads saw a file that is no rig's whole output (sizes %s)" % (len(bad_reads), bad_reads[:5]))
with open(shared, "rb") as f:
    if f.read() not in references:
        sys.exit("the final file is no rig's whole output")
left = sorted(os.listdir(os.path.dirname(shared)))
if left != ["shared.rigb"]:
    sys.exit("files left beside the output: %s" % left)
print("ok: %d compiles to one -o, all whole; %d reads, all whole" % (writers * 4, reads[0]))
