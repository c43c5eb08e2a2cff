<?xml version="1.0" encoding="utf-8"?>
<!--
  seed-rig.xml: a character's helper-bone expressions in the XML export format of the seed talk
  ("Test Data Analysis" and "Example Output" slides). Each <expression> holds the expression's
  internal text (ixp: inputs .I[n], output .O[0]), the output plug (o0), the input plugs
  (i0, i1, ...) and the output's initial value (init), exactly as the talk's exporter wrote them,
  Windows line endings (&#13;&#10;) and escaped comparisons (&lt; &gt;) included.

  The expression texts and output plugs are the slides'. Where the slide photo cut a line off
  (most input plug names, and the else branches of four if/else expressions), the missing part
  was filled in with what the visible part implies (the twin expression on the other side of the
  body, or the joint that drives that helper).
-->
<rig name="seed-character">
  <!-- "Example Output" slide, expression A: identical branches, merged by the compiler. -->
  <expression id="RightShoulderTop_AUTO_translateX"
    ixp="if (.I[0]&lt;0){.O[0] = -12 + (.I[0]/-30) + (.I[1]/30) + (.I[2]/50) + (.I[3]/20);}else{.O[0] = -12 + (.I[0]/-30) + (.I[1]/30) + (.I[2]/50) + (.I[3]/20);}"
    o0="RightShoulderTop_AUTO.translateX" init="-12"
    i0="RightShoulder.rotateY" i1="RightShoulder.rotateZ" i2="RightArm.rotateY" i3="RightArm.rotateZ"/>
  <!-- "Example Output" slide, expression B. -->
  <expression id="RightShoulderTop_AUTO_translateZ"
    ixp="if (.I[0]&lt;0){.O[0] =(.I[0]/-5)+(.I[1]/-3)+(.I[2]/-40);}else{.O[0] =(.I[0]/3)+(.I[1]/-3)+(.I[2]/-40);}"
    o0="RightShoulderTop_AUTO.translateZ" init="0"
    i0="RightShoulder.rotateY" i1="RightShoulder.rotateZ" i2="RightArm.rotateY"/>
  <!-- "Branching" slide, expression C. -->
  <expression id="RightElbow_AUTO_translateY"
    ixp="if(.I[0]&gt;=25){.O[0]=((.I[0]-25)/4)+(.I[1]/-60);}else{.O[0]=(.I[1]/-60);}"
    o0="RightElbow_AUTO.translateY" init="0"
    i0="RightForeArm.rotateZ" i1="RightForeArm.rotateY"/>
  <!-- "Test Data Analysis" slide. -->
  <expression ixp=".O[0] = 1.887 + (.I[0]/-20) + (.I[1]/-20);" o0="RightArmBackTwist_AUTO.translateZ" init="1.887" i0="RightArm.rotateX" i1="RightForeArm.rotateX"/>
  <expression ixp=".O[0] = 10 + .I[0]/-45 + .I[1]/-15;" o0="LeftShoulderFront_AUTO.translateZ" init="10" i0="LeftShoulder.rotateY" i1="LeftArm.rotateY"/>
  <expression ixp=".O[0] = 9 + .I[0]/10;" o0="LeftRearShoulderStrap_DYN.translateZ" init="9" i0="LeftShoulder.rotateZ"/>
  <expression ixp=".O[0] = (.I[0]/-60);" o0="LeftElbow_AUTO.translateX" init="0" i0="LeftForeArm.rotateY"/>
  <expression ixp=".O[0] =7 + .I[0]/-80" o0="LeftBreast_AUTO.translateZ" init="7" i0="LeftShoulder.rotateY"/>
  <expression ixp=".O[0] = .I[0]/20" o0="LeftBicep_AUTO.translateZ" init="0" i0="LeftArm.rotateX"/>
  <expression ixp=".O[0] = 10 + .I[0]/70;" o0="LeftBack_AUTO.translateZ" init="10" i0="LeftShoulder.rotateX"/>
  <expression ixp=".O[0] = -1.987 + .I[0]/20" o0="LeftArmReplace_AUTO.translateZ" init="-1.987" i0="LeftArm.rotateZ"/>
  <expression ixp="if (.I[0]&lt;0)&#13;&#10;{.O[0] = 13 - (.I[1]/-15) - (.I[0]/-40);}&#13;&#10;else&#13;&#10;{.O[0] = 13 - (.I[1]/-15);}" o0="LeftShoulderBack_AUTO.translateZ" init="13" i0="LeftShoulder.rotateY" i1="LeftShoulder.rotateZ"/>
  <expression ixp=".O[0] = -1.887 + (.I[0]/20) + (.I[1]/20)" o0="LeftArmBackTwist_AUTO.translateZ" init="-1.887" i0="LeftArm.rotateX" i1="LeftForeArm.rotateX"/>
  <expression ixp=".O[0]=.I[0]" o0="HipsMK_AUTO.translateZ" init="1.254" i0="Hips.translateZ"/>
  <expression ixp=".O[0] = 4 + .I[0]/20 + .I[1]/40;" o0="RightShoulderFront_AUTO.translateY" init="4" i0="RightShoulder.rotateZ" i1="RightArm.rotateZ"/>
  <expression ixp="if ((.I[0]) &gt; 0)&#13;&#10;{.O[0] = -12 + .I[0]/-20;}&#13;&#10;else&#13;&#10;{.O[0] = -12;}" o0="RightShoulderBlade_AUTO.translateY" init="-12" i0="RightShoulder.rotateZ"/>
  <expression ixp=".O[0] = 6 + (.I[0]/40)" o0="RightKneePad_AUTO.translateY" init="6" i0="RightLeg.rotateZ"/>
  <expression ixp=".O[0] = .I[0]/20;" o0="RightHeel_AUTO.translateY" init="0" i0="RightFootMK_AUTO.translateY"/>
  <expression ixp=".O[0]= (.I[0] - 102.79)/15" o0="RightFootMK_AUTO.translateY" init="0.0004" i0="RightFoot.translateY"/>
  <expression ixp=".O[0] = 8.321 + .I[0]/180 + .I[1]/180" o0="RightBreast_AUTO.translateY" init="8.321" i0="RightShoulder.rotateZ" i1="RightArm.rotateZ"/>
  <expression ixp="if (.I[0]&gt;0)&#13;&#10;{.O[0] = -9.558 ;}&#13;&#10;else&#13;&#10;{.O[0] = -9.558 + .I[0]/-30;}" o0="RightHip_AUTO.translateY" init="-9.558" i0="RightUpLeg.rotateZ"/>
  <expression ixp=".O[0] = -0.873 + .I[0]/35" o0="RightArmReplace_AUTO.translateY" init="-0.873" i0="RightArm.rotateY"/>
  <expression ixp=".O[0] = .I[0]/5" o0="RightArmLength_AUTO.translateY" init="0" i0="RightForeArm.translateX"/>
  <expression ixp=".O[0] = -0.873 + .I[0]/15 + .I[1]/30" o0="RightArmBackTwist_AUTO.translateY" init="-0.873" i0="RightArm.rotateX" i1="RightForeArm.rotateX"/>
  <expression ixp=".O[0] = 4 + .I[0]/20+ .I[1]/40;" o0="LeftShoulderFront_AUTO.translateY" init="4" i0="LeftShoulder.rotateZ" i1="LeftArm.rotateZ"/>
  <expression ixp="if ((.I[0]) &gt; 0)&#13;&#10;{.O[0] = -12 + .I[1]/20;}&#13;&#10;else&#13;&#10;{.O[0] = -12;}" o0="LeftShoulderBlade_AUTO.translateY" init="-12" i0="LeftShoulder.rotateZ" i1="LeftShoulder.rotateY"/>
  <expression ixp=".O[0] = -6 + (.I[0]/-40)" o0="LeftKneePad_AUTO.translateY" init="-6" i0="LeftLeg.rotateZ"/>
  <expression ixp=".O[0] = .I[0]/-20;" o0="LeftHeel_AUTO.translateY" init="0" i0="LeftFootMK_AUTO.translateY"/>
  <expression id="LeftFootMK_AUTO_translateYExpression" ixp=".O[0]= (.I[0] - 102.79)/15" o0="LeftFootMK_AUTO.translateY" init="0.0004" i0="LeftFoot.translateY"/>
  <expression ixp=".O[0] = 8.321 + .I[0]/180 + .I[1]/180" o0="LeftBreast_AUTO.translateY" init="8.321" i0="LeftShoulder.rotateZ" i1="LeftArm.rotateZ"/>
  <expression ixp=".O[0] = 0.973 + .I[0]/-35" o0="LeftArmReplace_AUTO.translateY" init="0.973" i0="LeftArm.rotateY"/>
  <expression ixp=".O[0] = .I[0]/-5" o0="LeftArmLength_AUTO.translateY" init="0" i0="LeftForeArm.translateX"/>
  <expression ixp=".O[0] = 0.973 + .I[0]/-15 + .I[1]/30" o0="LeftArmBackTwist_AUTO.translateY" init="0.973" i0="LeftArm.rotateX" i1="LeftForeArm.rotateX"/>
  <expression ixp=".O[0]=.I[0]- 4.88" o0="HipsMK_AUTO.translateY" init="97.817" i0="Hips.translateY"/>
  <expression ixp=".O[0] = 0.093 + .I[0]/-20;" o0="Belt_AUTO.translateY" init="0.093" i0="Spine.rotateZ"/>
  <expression ixp=".O[0] = 8 + .I[0]/-30;" o0="RightShoulderStrap_AUTO.translateX" init="8" i0="RightShoulder.rotateY"/>
</rig>
