<?xml version="1.0" encoding="utf-8"?>
<!-- Two expressions that drive each other: no evaluation order exists. -->
<rig name="cycle">
  <expression id="A_tx" ixp=".O[0] = .I[0] + 1;" o0="A.tx" init="0" i0="B.ty"/>
  <expression id="B_ty" ixp=".O[0] = .I[0] * 2;" o0="B.ty" init="0" i0="A.tx"/>
</rig>
