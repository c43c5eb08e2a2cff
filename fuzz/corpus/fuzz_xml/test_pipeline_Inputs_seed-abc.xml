<?xml version="1.0" encoding="utf-8"?>
<!-- The seed talk's three worked examples (READING.md A, B, C), as its exporter wrote them. -->
<rig name="seed-abc">
  <expression id="seedA"
    ixp="if (.I[0]&lt;0){.O[0] = -12 + (.I[0]/-30) + (.I[1]/30) + (.I[2]/50) + (.I[3]/20);}else{.O[0] = -12 + (.I[0]/-30) + (.I[1]/30) + (.I[2]/50) + (.I[3]/20);}"
    o0="RightShoulderTop_AUTO.translateX" init="-12"
    i0="RightShoulder.rotateY" i1="RightShoulder.rotateZ" i2="RightArm.rotateY" i3="RightArm.rotateZ"/>
  <expression id="seedB"
    ixp="if (.I[0]&lt;0){.O[0] =(.I[0]/-5)+(.I[1]/-3)+(.I[2]/-40);}else{.O[0] =(.I[0]/3)+(.I[1]/-3)+(.I[2]/-40);}"
    o0="RightShoulderTop_AUTO.translateZ" init="0"
    i0="RightShoulder.rotateY" i1="RightShoulder.rotateZ" i2="RightArm.rotateY"/>
  <expression id="seedC"
    ixp="if(.I[0]&gt;=25){.O[0]=((.I[0]-25)/4)+(.I[1]/-60);}else{.O[0]=(.I[1]/-60);}"
    o0="RightElbow_AUTO.translateY" init="0"
    i0="RightForeArm.rotateZ" i1="RightForeArm.rotateY"/>
</rig>
