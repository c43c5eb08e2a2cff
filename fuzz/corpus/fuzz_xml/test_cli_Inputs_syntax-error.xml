<rig><expression ixp=".O[0] = (.I[0] + ;" o0="A.tx" i0="B.tx"/></rig>
