<!--
Lowering at -O0 shows the program as written: one const per literal, one
input per read, if-conversion into select, MEL int typing (idiv, trunc).
RUN: %rigc compile %s --emit=ir -O0 | FileCheck %s

An output assigned on one path keeps its init value (7) on the other.
CHECK-LABEL: expr @one_path
CHECK-NEXT:    %0 = input 0
CHECK-NEXT:    %1 = const 0
CHECK-NEXT:    %2 = cmpgt %0, %1
CHECK-NEXT:    %3 = const 5
CHECK-NEXT:    %4 = const 7
CHECK-NEXT:    %5 = select %2, %3, %4
CHECK-NEXT:    %6 = const 2
CHECK-NEXT:    output 0, %5
CHECK-NEXT:    output 1, %6
CHECK-NEXT:  }

int / int is idiv, % is rem, an int local truncates a float, a float input
makes the division a float div; unary minus is neg, unary plus nothing.
CHECK-LABEL: expr @typing
CHECK-NEXT:    %0 = const 2.7
CHECK-NEXT:    %1 = trunc %0
CHECK-NEXT:    %2 = const 1
CHECK-NEXT:    %3 = const 2
CHECK-NEXT:    %4 = idiv %2, %3
CHECK-NEXT:    %5 = const 7
CHECK-NEXT:    %6 = const 3
CHECK-NEXT:    %7 = rem %5, %6
CHECK-NEXT:    %8 = input 0
CHECK-NEXT:    %9 = neg %8
CHECK-NEXT:    %10 = div %9, %1
CHECK-NEXT:    output 0, %4
CHECK-NEXT:    output 1, %7
CHECK-NEXT:    output 2, %10
CHECK-NEXT:  }

Both branches assign: the merge selects between them, no init constant.
CHECK-LABEL: expr @both_paths
CHECK-NEXT:    %0 = input 0
CHECK-NEXT:    %1 = const 0
CHECK-NEXT:    %2 = cmplt %0, %1
CHECK-NEXT:    %3 = input 0
CHECK-NEXT:    %4 = const 1
CHECK-NEXT:    %5 = neg %4
CHECK-NEXT:    %6 = div %3, %5
CHECK-NEXT:    %7 = input 0
CHECK-NEXT:    %8 = const 3
CHECK-NEXT:    %9 = div %7, %8
CHECK-NEXT:    %10 = select %2, %6, %9
CHECK-NEXT:    output 0, %10
CHECK-NEXT:  }
-->
<rig>
  <expression id="one_path" ixp="if (.I[0] &gt; 0) .O[0] = 5; .O[1] = 2;" o0="A.tx" o1="A.ty" init="7 9" i0="B.rx"/>
  <expression id="typing" ixp="int $i = 2.7; .O[0] = 1/2; .O[1] = 7 % 3; .O[2] = -+.I[0] / $i;" o0="A.tz" o1="A.rx" o2="A.ry" i0="B.rx"/>
  <expression id="both_paths" ixp="if (.I[0]&lt;0)&#13;&#10;{.O[0] = .I[0]/-1;}&#13;&#10;else&#13;&#10;{.O[0] = .I[0]/3;}" o0="A.rz" i0="B.rx"/>
</rig>
