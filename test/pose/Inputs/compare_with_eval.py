"""Runs `rigc pose --channels`, feeds the channels it read to `rigc eval` of the
rig's expression files, and checks that eval's outputs equal what pose wrote."""
import json, os, subprocess, sys

rigc, rig, pose, tmp = sys.argv[1:5]
posed = json.loads(subprocess.check_output([rigc, "pose", rig, "--pose", pose, "--channels"]))
channels = posed["channels"]
with open(tmp + ".read.json", "w") as f:
    json.dump(channels["read"], f)
with open(rig) as f:
    files = [os.path.join(os.path.dirname(rig), e) for e in json.load(f)["expressions"]]
evaluated = json.loads(subprocess.check_output([rigc, "eval", *files, "--inputs", tmp + ".read.json"]))
if evaluated != channels["written"]:
    sys.exit("mismatch:\n pose: %s\n eval: %s" % (channels["written"], evaluated))
for plug, value in sorted(evaluated.items()):
    print("%s = %r" % (plug, value))
print("%d written channels match rigc eval" % len(evaluated))
