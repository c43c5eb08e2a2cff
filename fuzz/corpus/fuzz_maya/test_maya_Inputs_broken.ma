//Maya ASCII 2020 scene
createNode expression -n "driver_ex";
	setAttr ".ixp" -type "string" ".O[0] = .I[0] * 2;\n.O[1] = 3;\nsetAttr \"lamp.intensity\" 1;";
connectAttr "a.tx" "driver_ex.in[0]";
connectAttr "driver_ex.out[0]" "b.tx";
createNode expression -n "typo_ex";
	setAttr ".ixp" -type "string" ".O[0] = clmap(0, 1, .I[0]);";
connectAttr "a.ty" "typo_ex.in[0]";
connectAttr "typo_ex.out[0]" "b.ty";
