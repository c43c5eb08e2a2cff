<!--
Reading an output is an error: outputs are write-only.
RUN: not %rigc compile %s --emit=ir 2>&1 | FileCheck %s
CHECK: read-output.xml:[[@LINE+5]]:41: error: cannot read output '.O[0]': outputs are write-only (use a local variable to reuse the value)
CHECK-NEXT: {{^}}<expression ixp=".O[0] = .I[0]; .O[1] = .O[0] * 2;" o0="A.tx" o1="A.ty" i0="B.rx"/>
CHECK-NEXT: {{^                                        \^~~~~$}}
-->
<rig>
<expression ixp=".O[0] = .I[0]; .O[1] = .O[0] * 2;" o0="A.tx" o1="A.ty" i0="B.rx"/>
</rig>
