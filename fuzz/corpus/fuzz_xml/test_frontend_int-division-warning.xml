<!--
A warning alone does not fail the compile; 1/3 still lowers to idiv (0).
RUN: %rigc compile %s --emit=ir -O0 2>&1 | FileCheck %s
CHECK: int-division-warning.xml:[[@LINE+5]]:29: warning: integer division 1/3 is 0 in MEL; write 1.0/3 for a fraction
CHECK: idiv
CHECK-NOT: error
-->
<rig>
  <expression ixp=".O[0] = 1/3 + .I[0];" o0="A.tx" i0="B.rx"/>
</rig>
