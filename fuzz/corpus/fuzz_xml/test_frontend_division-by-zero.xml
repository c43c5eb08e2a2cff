<!--
Division or remainder by a literal zero is an error; an int division of
constants that drops a remainder is a warning (MEL truncates it).
RUN: not %rigc compile %s --emit=ir 2>&1 | FileCheck %s
CHECK: division-by-zero.xml:[[@LINE+8]]:36: error: division by zero
CHECK-NEXT: {{^}}  <expression ixp=".O[0] = .I[0] / 0;" o0="A.tx" i0="B.rx"/>
CHECK-NEXT: {{^                                   \^$}}
CHECK: division-by-zero.xml:[[@LINE+6]]:36: error: remainder ('%') by zero
CHECK: division-by-zero.xml:[[@LINE+6]]:38: warning: integer division 1/3 is 0 in MEL; write 1.0/3 for a fraction
CHECK: division-by-zero.xml:[[@LINE+6]]:39: warning: integer division -7/2 is -3 in MEL; write -7.0/2 for a fraction
-->
<rig>
  <expression ixp=".O[0] = .I[0] / 0;" o0="A.tx" i0="B.rx"/>
  <expression ixp=".O[0] = .I[0] % -0.0;" o0="A.ty" i0="B.rx"/>
  <expression ixp=".O[0] = .I[0] * (1/3);" o0="A.tz" i0="B.rx"/>
  <expression ixp=".O[0] = .I[0] * (-7/2) + 4/2;" o0="A.rx" i0="B.rx"/>
</rig>
