import json, sys

def fnv1a32(text):
    h = 2166136261
    for b in text.encode("utf-8"):
        h = ((h ^ b) * 16777619) & 0xFFFFFFFF
    return h

named = json.load(open(sys.argv[1]))
stripped = json.load(open(sys.argv[2]))
assert len(named) == len(stripped), (len(named), len(stripped))
for name, value in named.items():
    key = "#%08x" % fnv1a32(name)
    assert key in stripped, (name, key)
    assert stripped[key] == value, (name, stripped[key], value)
print(f"{len(named)} outputs, every value equal, every hash the FNV-1a of its name")
