import math, json
def mul(a,b): return [[sum(a[i][k]*b[k][j] for k in range(4)) for j in range(4)] for i in range(4)]
def T(x,y,z): return [[1,0,0,0],[0,1,0,0],[0,0,1,0],[x,y,z,1]]
def Rx(d):
    c,s=math.cos(math.radians(d)),math.sin(math.radians(d)); return [[1,0,0,0],[0,c,s,0],[0,-s,c,0],[0,0,0,1]]
def Ry(d):
    c,s=math.cos(math.radians(d)),math.sin(math.radians(d)); return [[c,0,-s,0],[0,1,0,0],[s,0,c,0],[0,0,0,1]]
def Rz(d):
    c,s=math.cos(math.radians(d)),math.sin(math.radians(d)); return [[c,s,0,0],[-s,c,0,0],[0,0,1,0],[0,0,0,1]]
flat=lambda m:[round(v,7)+0.0 for r in m for v in r]
hips=T(0.05,1.0,0.1); spine=mul(T(0,0.1,0),hips); shoulder=mul(T(0.05,0.4,0),spine)
leftUpLeg=mul(T(0.1,-0.05,0),hips)
arm=mul(mul(mul(Rx(20),Rz(30)),T(0.15,0,0)),shoulder)
fore=mul(mul(Ry(-45),T(0.28,0,0)),arm)
pose={"Hips":flat(hips),"LeftUpLeg":flat(leftUpLeg),"Spine":flat(spine),"LeftShoulder":flat(shoulder),"LeftArm":flat(arm),"LeftForeArm":flat(fore)}
out="{\n"+",\n".join('  "%s": [%s]'%(k,", ".join(("%.7g"%v) for v in m)) for k,m in pose.items())+"\n}\n"
import os; open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "walk-frame.json"), "w").write(out)
print(out)
