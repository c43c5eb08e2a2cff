//Maya ASCII 2018 scene
//Name: arm.ma
//Codeset: UTF-8
// A small arm for docs/tutorial.md: two helper-bone expressions, written as Maya
// saves them. The elbow corrective reads the forearm's bend through a unitConversion
// (Maya's radians to the degrees an expression sees, x57.2958); the twist writes a
// rotation back through another (degrees -> radians, x0.0174533). rigc's plugs hold
// degrees, as the channel box shows, so both compile to no multiply.
// L_Arm.elbowPush is a plain float attribute (no conversion).
requires maya "2018";
currentUnit -l centimeter -a degree -t film;
fileInfo "application" "maya";
createNode joint -n "L_Arm";
	addAttr -ci true -k true -sn "elbowPush" -ln "elbowPush" -at "double";
createNode joint -n "L_ForeArm" -p "L_Arm";
createNode joint -n "L_Elbow_AUTO" -p "L_Arm";
createNode joint -n "L_ForeArmTwist_AUTO" -p "L_ForeArm";
createNode expression -n "L_Elbow_AUTO_ex";
	setAttr -k on ".nds";
	setAttr -s 2 ".in";
	setAttr -s 2 ".out";
	setAttr ".ixp" -type "string" (
		"// push the elbow pad out once the forearm bends past 30 degrees\n"
		+ "if (.I[0] > 30) {\n  .O[0] = 2 + (.I[0] - 30) / 20;\n} else {\n  .O[0] = 2;\n}\n"
		+ ".O[1] = clamp(0, 1, .I[0] / 90) * .I[1];");
createNode expression -n "L_ForeArmTwist_AUTO_ex";
	setAttr -s 1 ".in";
	setAttr -s 1 ".out";
	setAttr ".ixp" -type "string" ".O[0] = .I[0] * 0.5;";
createNode unitConversion -n "unitConversion1";
	setAttr ".cf" 57.295779513082323;
createNode unitConversion -n "unitConversion3";
	setAttr ".cf" 57.295779513082323;
createNode unitConversion -n "unitConversion2";
	setAttr ".cf" 0.017453292519943295;
connectAttr "L_ForeArm.rz" "unitConversion1.i";
connectAttr "unitConversion1.o" "L_Elbow_AUTO_ex.in[0]";
connectAttr "L_Arm.elbowPush" "L_Elbow_AUTO_ex.in[1]";
connectAttr "L_Elbow_AUTO_ex.out[0]" "L_Elbow_AUTO.tx";
connectAttr "L_Elbow_AUTO_ex.out[1]" "L_Elbow_AUTO.ty";
connectAttr "L_ForeArm.rx" "unitConversion3.i";
connectAttr "unitConversion3.o" "L_ForeArmTwist_AUTO_ex.in[0]";
connectAttr "L_ForeArmTwist_AUTO_ex.out[0]" "unitConversion2.i";
connectAttr "unitConversion2.o" "L_ForeArmTwist_AUTO.rx";
