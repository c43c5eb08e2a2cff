<!--
Malformed XML is reported with tinyxml2's line.
RUN: not %rigc compile %s --emit=ir 2>&1 | FileCheck %s
CHECK: malformed.xml:[[@LINE+4]]:3: error: malformed XML: XML_ERROR_PARSING_ATTRIBUTE
-->
<rig>
  <expression ixp=".O[0] = 1;" o0="A.tx"/>
  <expression ixp=".O[0] = 2; o0="A.ty"/>
</rig>
