<?xml version="1.0" encoding="utf-8"?>
<rig>
  <expression id="elbow_ex" ixp="if (.I[0] &gt; 30) { .O[0] = 2 + (.I[0] - 30) / 20; } else { .O[0] = 2; }"
              i0="L_ForeArm.rz" o0="L_Elbow_AUTO.tx"/>
  <expression id="twist_ex" ixp=".O[0] = .I[0] * 0.5;" i0="L_ForeArm.rotateX" o0="L_ForeArmTwist_AUTO.rx"/>
  <expression id="pad_ex" ixp=".O[0] = .I[0] * .I[1];" i0="L_Elbow_AUTO.translateX" i1="L_Arm.elbowPush"
              o0="L_Pad_AUTO.ty"/>
</rig>
