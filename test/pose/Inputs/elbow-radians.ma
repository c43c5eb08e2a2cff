//Maya ASCII 2018 scene
requires maya "2018";
currentUnit -l centimeter -a radian -t film;
createNode joint -n "L_Arm";
createNode joint -n "L_ForeArm" -p "L_Arm";
createNode joint -n "L_Elbow_AUTO" -p "L_Arm";
createNode expression -n "L_Elbow_AUTO_ex";
	setAttr ".ixp" -type "string" "if (.I[0] > 0.5235987755982988) { .O[0] = 2 + (.I[0] - 0.5235987755982988) * 2.864788975654116; } else { .O[0] = 2; }";
connectAttr "L_ForeArm.rz" "L_Elbow_AUTO_ex.in[0]";
connectAttr "L_Elbow_AUTO_ex.out[0]" "L_Elbow_AUTO.tx";
