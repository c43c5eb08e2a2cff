<rig>
  <expression ixp=".O[0] = 10 + .I[0]/4;" o0="Hand.linear" i0="Driver.rotateX"/>
  <expression ixp=".O[0] = 1/2 + 7 % 3;" o0="Hand.int"/>
  <expression ixp=".O[0] = 1.0/2 + 7.5 % 2;" o0="Hand.float"/>
  <expression ixp=".O[0] = clamp(0, 1, .I[0] - 5);" o0="Hand.clamp" i0="Driver.rotateX"/>
  <expression ixp="if (.I[0] &lt; 0) .O[0] = 3;" o0="Hand.init" init="42" i0="Driver.rotateX"/>
  <expression ixp=".O[0] = .I[0] + 0.25;" o0="Chain.b" i0="Chain.a"/>
  <expression ixp=".O[0] = .I[0] * 2;" o0="Chain.a" i0="Driver.rotateX"/>
</rig>
