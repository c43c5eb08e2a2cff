<?xml version="1.0" encoding="utf-8"?>
<!-- The seed talk's examples A and B ("Example Output") and C ("Branching"), and an
     expression that reads A's output, so the rig has a dependency. -->
<rig name="seed-examples">
  <expression id="Follow_AUTO_translateX"
    ixp=".O[0] = .I[0] * 0.5 - .I[1];"
    o0="Follow_AUTO.translateX" init="0"
    i0="RightShoulderTop_AUTO.translateX" i1="RightElbow_AUTO.translateY"/>
  <expression id="RightShoulderTop_AUTO_translateX"
    ixp="if (.I[0]&lt;0){.O[0] = -12 + (.I[0]/-30) + (.I[1]/30) + (.I[2]/50) + (.I[3]/20);}else{.O[0] = -12 + (.I[0]/-30) + (.I[1]/30) + (.I[2]/50) + (.I[3]/20);}"
    o0="RightShoulderTop_AUTO.translateX" init="-12"
    i0="RightShoulder.rotateY" i1="RightShoulder.rotateZ" i2="RightArm.rotateY" i3="RightArm.rotateZ"/>
  <expression id="RightShoulderTop_AUTO_translateZ"
    ixp="if (.I[0]&lt;0){.O[0] =(.I[0]/-5)+(.I[1]/-3)+(.I[2]/-40);}else{.O[0] =(.I[0]/3)+(.I[1]/-3)+(.I[2]/-40);}"
    o0="RightShoulderTop_AUTO.translateZ" init="0"
    i0="RightShoulder.rotateY" i1="RightShoulder.rotateZ" i2="RightArm.rotateY"/>
  <expression id="RightElbow_AUTO_translateY"
    ixp="if(.I[0]&gt;=25){.O[0]=((.I[0]-25)/4)+(.I[1]/-60);}else{.O[0]=(.I[1]/-60);}"
    o0="RightElbow_AUTO.translateY" init="0"
    i0="RightForeArm.rotateZ" i1="RightForeArm.rotateY"/>
</rig>
