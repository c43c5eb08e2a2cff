//Maya ASCII 2018 scene
requires maya "2018";
currentUnit -l centimeter -a degree -t film;
createNode joint -n "L_Arm";
createNode joint -n "L_ForeArm" -p "L_Arm";
createNode joint -n "L_Elbow_AUTO" -p "L_Arm";
createNode expression -n "L_Elbow_AUTO_ex";
	setAttr -s 1 ".in";
	setAttr -s 1 ".out";
	setAttr ".ixp" -type "string" "if (.I[0] > 30) { .O[0] = 2 + (.I[0] - 30) / 20; } else { .O[0] = 2; }";
createNode unitConversion -n "unitConversion1";
	setAttr ".cf" 57.295779513082323;
connectAttr "L_ForeArm.rz" "unitConversion1.i";
connectAttr "unitConversion1.o" "L_Elbow_AUTO_ex.in[0]";
connectAttr "L_Elbow_AUTO_ex.out[0]" "L_Elbow_AUTO.tx";
