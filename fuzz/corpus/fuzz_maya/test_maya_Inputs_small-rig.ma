//Maya ASCII 2018 scene
//Name: small-rig.ma
//Codeset: UTF-8
requires maya "2018";
currentUnit -l centimeter -a degree -t film;
fileInfo "application" "maya";
createNode transform -n "grp";
	rename -uid "6207AE83-4E8B-C8CD-6E2C-46BA5DECE790";
createNode joint -n "Tongue_M" -p "grp";
	setAttr ".t" -type "double3" 1 2 3 ;
	setAttr ".jo" -type "double3" 0 0 90 ;
createNode expression -n "tongue_rotate_ex";
	rename -uid "1A2B3C4D-0000-0000-0000-000000000001";
	setAttr -k on ".nds";
	setAttr -s 3 ".in[2:3]"  10 0.5;
	setAttr -s 4 ".in";
	setAttr -s 2 ".out";
	setAttr ".ixp" -type "string" (
		"//tongue_rotate_ex: say \"hi\"\n.O[0]=.I[0]*.I[1]*clamp(0,1,(.I[2]-9));\n"
		+ ".O[1]=.I[1] > 0.5 ? .I[3] : .I[2];");
createNode expression -n "ns:simple_ex";
	setAttr ".ixp" -type "string" ".O[0] = .I[0] * 250";
createNode unitConversion -n "unitConversion570";
	setAttr ".cf" 57.295779513082323;
createNode unitConversion -n "unitConversion571";
	setAttr ".cf" 0.017453292519943295;
createNode mesh -n "bigShape";
	setAttr -s 4 ".vt[0:3]"  -0.5 -0.5 0.5 0.5 -0.5 0.5 -0.5 0.5 0.5 0.5 0.5 0.5;
	setAttr ".ixp" -type "string" "not an expression node: ignored";
select -ne :time1;
	setAttr ".o" 1;
connectAttr ":time1.o" "tongue_rotate_ex.tim";
connectAttr "unitConversion570.o" "tongue_rotate_ex.in[0]";
connectAttr "Tongue_M.rotateWeight" "tongue_rotate_ex.in[1]";
connectAttr "Tongue_M.rx" "unitConversion570.i";
connectAttr "tongue_rotate_ex.out[0]" "unitConversion571.i";
connectAttr "unitConversion571.o" "|grp|c_GRP_tongue_joint2.rx";
connectAttr "tongue_rotate_ex.out[1]" "grp.ty" -f;
connectAttr "ctrl:node.tx" "ns:simple_ex.in[0]";
connectAttr "ns:simple_ex.out[0]" "ctrl:other.sz";
