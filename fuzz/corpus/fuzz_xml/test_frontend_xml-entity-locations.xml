<!--
Errors inside an ixp attribute point at the .xml file itself, past entities
such as &#13;&#10; (a line break inside the attribute) and &lt;.
RUN: not %rigc compile %s --emit=ir 2>&1 | FileCheck %s
CHECK: xml-entity-locations.xml:[[@LINE+8]]:54: error: unknown function 'lenstep'; did you mean 'linstep'?
CHECK-NEXT: {{^}}<expression ixp="if (.I[0] &lt; 0)&#13;&#10;{.O[0] = lenstep(0, 1, .I[0]);}" o0="A.tx" i0="B.rx"/>
CHECK-NEXT: {{^                                                     \^~~~~~~$}}
CHECK: xml-entity-locations.xml:[[@LINE+6]]:34: error: '.I[1]' has no plug: the <expression> element has no 'i1' attribute
CHECK: xml-entity-locations.xml:[[@LINE+5]]:18: error: '.O[1]' has no plug: the <expression> element has no 'o1' attribute
CHECK: xml-entity-locations.xml:[[@LINE+7]]:48: error: expected an expression, found ';'
-->
<rig>
<expression ixp="if (.I[0] &lt; 0)&#13;&#10;{.O[0] = lenstep(0, 1, .I[0]);}" o0="A.tx" i0="B.rx"/>
<expression ixp=".O[1] = .I[0] + .I[1];" o0="A.ty" i0="B.rx"/>
<expression
    id="multi_line"
    ixp="&#13;&#10;.O[0] =&#9;&#32;.I[0] &gt;= ;" o0="A.tz" i0="B.rx"/>
</rig>
