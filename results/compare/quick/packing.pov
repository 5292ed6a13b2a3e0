// Written by shearbox (report/povray_snapshot.cpp): the packing, spheres coloured by body.
#version 3.7;
global_settings { assumed_gamma 1.0 }
background { color rgb <1, 1, 1> }
camera { location <0.0710434, 0.0662733, -0.109268> look_at <0, 0.00615962, 2.96361e-05> right x*640/480 angle 40 }
light_source { <0.124827, 0.38064, -0.18721> color rgb <1, 1, 1> }
light_source { <0.0710434, 0.0662733, -0.109268> color rgb <0.4, 0.4, 0.4> shadowless }
sphere { <-0.00151595, -0.0103035, 0.0115728>, 0.0042154 pigment { color rgb <0.950, 0.332, 0.332> } finish { phong 0.3 } }
sphere { <-0.00737056, -0.00812826, 0.0125595>, 0.0042154 pigment { color rgb <0.950, 0.332, 0.332> } finish { phong 0.3 } }
sphere { <-0.0112008, 0.00426473, 0.0162838>, 0.00355489 pigment { color rgb <0.332, 0.513, 0.950> } finish { phong 0.3 } }
sphere { <-0.0104634, 0.00443719, 0.0215621>, 0.00355489 pigment { color rgb <0.332, 0.513, 0.950> } finish { phong 0.3 } }
sphere { <-0.0221392, -0.0198546, 0.00194418>, 0.00296265 pigment { color rgb <0.693, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0219318, -0.0160526, 0.00423561>, 0.00296265 pigment { color rgb <0.693, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.0208154, 0.00588093, 0.0195359>, 0.00434343 pigment { color rgb <0.950, 0.332, 0.873> } finish { phong 0.3 } }
sphere { <0.0207578, -0.000519759, 0.0207504>, 0.00434343 pigment { color rgb <0.950, 0.332, 0.873> } finish { phong 0.3 } }
sphere { <0.0162425, 0.00768337, -0.0210339>, 0.00307948 pigment { color rgb <0.332, 0.950, 0.847> } finish { phong 0.3 } }
sphere { <0.0162139, 0.00316315, -0.0219847>, 0.00307948 pigment { color rgb <0.332, 0.950, 0.847> } finish { phong 0.3 } }
sphere { <-0.00862042, -0.0207796, -0.0158107>, 0.00340255 pigment { color rgb <0.950, 0.667, 0.332> } finish { phong 0.3 } }
sphere { <-0.0102078, -0.0163256, -0.0138893>, 0.00340255 pigment { color rgb <0.950, 0.667, 0.332> } finish { phong 0.3 } }
sphere { <-0.0156752, 0.00152513, -0.00960826>, 0.00317819 pigment { color rgb <0.486, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.0204066, 0.00124169, -0.00909817>, 0.00317819 pigment { color rgb <0.486, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.00522715, 0.0146076, 0.0148035>, 0.004052 pigment { color rgb <0.359, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.00883595, 0.0127759, 0.0102687>, 0.004052 pigment { color rgb <0.359, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.0159067, -0.0170588, 0.00335674>, 0.0032832 pigment { color rgb <0.950, 0.332, 0.539> } finish { phong 0.3 } }
sphere { <0.0175617, -0.0202331, 0.0067388>, 0.0032832 pigment { color rgb <0.950, 0.332, 0.539> } finish { phong 0.3 } }
sphere { <-0.00802429, 0.0052169, -0.00193874>, 0.00431587 pigment { color rgb <0.332, 0.719, 0.950> } finish { phong 0.3 } }
sphere { <-0.00719115, 0.011631, -0.00221244>, 0.00431587 pigment { color rgb <0.332, 0.719, 0.950> } finish { phong 0.3 } }
sphere { <0.000612336, 0.0163217, 0.0085505>, 0.00350364 pigment { color rgb <0.899, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.00336896, 0.0164421, 0.0130233>, 0.00350364 pigment { color rgb <0.899, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0210667, -0.00364797, 0.0210637>, 0.00403663 pigment { color rgb <0.820, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.0192078, -0.00622622, 0.0159102>, 0.00403663 pigment { color rgb <0.820, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0172493, 0.0166922, -0.00138787>, 0.00369002 pigment { color rgb <0.332, 0.950, 0.640> } finish { phong 0.3 } }
sphere { <0.017438, 0.0188723, -0.00647197>, 0.00369002 pigment { color rgb <0.332, 0.950, 0.640> } finish { phong 0.3 } }
sphere { <-0.0169817, 0.00327636, 0.0120527>, 0.00373565 pigment { color rgb <0.950, 0.460, 0.332> } finish { phong 0.3 } }
sphere { <-0.0187648, 0.00796783, 0.0145447>, 0.00373565 pigment { color rgb <0.950, 0.460, 0.332> } finish { phong 0.3 } }
sphere { <0.00551502, 0.0145556, -0.0154706>, 0.00395942 pigment { color rgb <0.332, 0.385, 0.950> } finish { phong 0.3 } }
sphere { <0.00721105, 0.0133966, -0.0210432>, 0.00395942 pigment { color rgb <0.332, 0.385, 0.950> } finish { phong 0.3 } }
sphere { <-0.0213216, 0.00883909, -0.00824294>, 0.00368202 pigment { color rgb <0.565, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0213208, 0.0136548, -0.00553865>, 0.00368202 pigment { color rgb <0.565, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0213802, 0.00796976, -0.00101422>, 0.00363879 pigment { color rgb <0.950, 0.332, 0.745> } finish { phong 0.3 } }
sphere { <-0.0211923, 0.00270423, -0.00243923>, 0.00363879 pigment { color rgb <0.950, 0.332, 0.745> } finish { phong 0.3 } }
sphere { <-0.0140349, -0.00051863, -0.0163345>, 0.00404225 pigment { color rgb <0.332, 0.926, 0.950> } finish { phong 0.3 } }
sphere { <-0.0135751, -0.00616503, -0.0141732>, 0.00404225 pigment { color rgb <0.332, 0.926, 0.950> } finish { phong 0.3 } }
sphere { <-0.0148137, -0.00752692, -0.0062569>, 0.00322326 pigment { color rgb <0.950, 0.794, 0.332> } finish { phong 0.3 } }
sphere { <-0.0144253, -0.0123457, -0.0063275>, 0.00322326 pigment { color rgb <0.950, 0.794, 0.332> } finish { phong 0.3 } }
sphere { <0.0210913, -0.0124014, 0.00542414>, 0.00415815 pigment { color rgb <0.614, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0178996, -0.00878824, 0.00146666>, 0.00415815 pigment { color rgb <0.614, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.0199251, 0.00759398, -0.0189743>, 0.00417473 pigment { color rgb <0.332, 0.950, 0.434> } finish { phong 0.3 } }
sphere { <-0.0156187, 0.0104042, -0.0154006>, 0.00417473 pigment { color rgb <0.332, 0.950, 0.434> } finish { phong 0.3 } }
sphere { <0.00258583, -0.0212366, -0.0212758>, 0.00388923 pigment { color rgb <0.950, 0.332, 0.411> } finish { phong 0.3 } }
sphere { <0.00126509, -0.0155543, -0.0212956>, 0.00388923 pigment { color rgb <0.950, 0.332, 0.411> } finish { phong 0.3 } }
sphere { <-0.01183, 0.0196833, 0.0145115>, 0.00428298 pigment { color rgb <0.332, 0.592, 0.950> } finish { phong 0.3 } }
sphere { <-0.0103638, 0.0186918, 0.0206873>, 0.00428298 pigment { color rgb <0.332, 0.592, 0.950> } finish { phong 0.3 } }
sphere { <-0.011748, -0.0101194, -0.0216842>, 0.00340536 pigment { color rgb <0.772, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0141605, -0.0146219, -0.021682>, 0.00340536 pigment { color rgb <0.772, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0173883, -0.0112388, 0.00167686>, 0.00418888 pigment { color rgb <0.948, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.0129343, -0.0148616, 0.00422974>, 0.00418888 pigment { color rgb <0.948, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0154196, -0.00451935, 0.0164499>, 0.00376562 pigment { color rgb <0.332, 0.950, 0.768> } finish { phong 0.3 } }
sphere { <0.0137529, -0.00679196, 0.021345>, 0.00376562 pigment { color rgb <0.332, 0.950, 0.768> } finish { phong 0.3 } }
sphere { <-0.0107204, -0.0217232, -0.00228005>, 0.00352776 pigment { color rgb <0.950, 0.588, 0.332> } finish { phong 0.3 } }
sphere { <-0.00611883, -0.0217231, 0.000332758>, 0.00352776 pigment { color rgb <0.950, 0.588, 0.332> } finish { phong 0.3 } }
sphere { <0.0163352, -0.0105472, -0.00542413>, 0.0032942 pigment { color rgb <0.408, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0205086, -0.0110628, -0.00801899>, 0.0032942 pigment { color rgb <0.408, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.000904467, -0.00232048, -0.0068116>, 0.00385454 pigment { color rgb <0.438, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.00427232, -0.00196533, -0.00426128>, 0.00385454 pigment { color rgb <0.438, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.00464042, -0.00432965, 0.0208289>, 0.00428503 pigment { color rgb <0.950, 0.332, 0.618> } finish { phong 0.3 } }
sphere { <-0.00421036, 0.00139271, 0.0179335>, 0.00428503 pigment { color rgb <0.950, 0.332, 0.618> } finish { phong 0.3 } }
sphere { <-0.00686245, 0.0204476, -0.000412402>, 0.00430269 pigment { color rgb <0.332, 0.798, 0.950> } finish { phong 0.3 } }
sphere { <-0.00120887, 0.0204924, 0.00270039>, 0.00430269 pigment { color rgb <0.332, 0.798, 0.950> } finish { phong 0.3 } }
sphere { <-0.000900022, 0.00523835, 0.0088232>, 0.00324089 pigment { color rgb <0.950, 0.922, 0.332> } finish { phong 0.3 } }
sphere { <-0.00133867, 0.0100684, 0.00915676>, 0.00324089 pigment { color rgb <0.950, 0.922, 0.332> } finish { phong 0.3 } }
sphere { <0.0222427, -0.0151211, -0.0221502>, 0.00299534 pigment { color rgb <0.742, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0186783, -0.0123904, -0.0219919>, 0.00299534 pigment { color rgb <0.742, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.00490932, 0.00664007, -0.00585644>, 0.00295452 pigment { color rgb <0.332, 0.950, 0.561> } finish { phong 0.3 } }
sphere { <0.000747704, 0.00808799, -0.00633097>, 0.00295452 pigment { color rgb <0.332, 0.950, 0.561> } finish { phong 0.3 } }
sphere { <0.00592766, 0.00674203, -0.0134545>, 0.00412518 pigment { color rgb <0.950, 0.381, 0.332> } finish { phong 0.3 } }
sphere { <0.0023365, 0.00170744, -0.0132426>, 0.00412518 pigment { color rgb <0.950, 0.381, 0.332> } finish { phong 0.3 } }
sphere { <-0.0152564, 0.00951942, 0.00847224>, 0.00352586 pigment { color rgb <0.332, 0.464, 0.950> } finish { phong 0.3 } }
sphere { <-0.0160813, 0.00623518, 0.00440966>, 0.00352586 pigment { color rgb <0.332, 0.464, 0.950> } finish { phong 0.3 } }
sphere { <0.00150342, -0.00617666, -0.0147668>, 0.00329804 pigment { color rgb <0.644, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.00306699, -0.00435907, -0.0152971>, 0.00329804 pigment { color rgb <0.644, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0152021, -0.00822833, 0.0216346>, 0.003268 pigment { color rgb <0.950, 0.332, 0.824> } finish { phong 0.3 } }
sphere { <-0.0119457, -0.00456576, 0.0217408>, 0.003268 pigment { color rgb <0.950, 0.332, 0.824> } finish { phong 0.3 } }
sphere { <-0.016747, 0.00763677, 0.0214925>, 0.00355277 pigment { color rgb <0.332, 0.950, 0.896> } finish { phong 0.3 } }
sphere { <-0.0214611, 0.00525941, 0.0207677>, 0.00355277 pigment { color rgb <0.332, 0.950, 0.896> } finish { phong 0.3 } }
sphere { <0.0154543, -0.00864859, -0.0114533>, 0.00337896 pigment { color rgb <0.950, 0.715, 0.332> } finish { phong 0.3 } }
sphere { <0.0146861, -0.013258, -0.0134161>, 0.00337896 pigment { color rgb <0.950, 0.715, 0.332> } finish { phong 0.3 } }
sphere { <0.00657283, 0.0126079, 0.00811426>, 0.00368309 pigment { color rgb <0.535, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.00565427, 0.0073435, 0.00951563>, 0.00368309 pigment { color rgb <0.535, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.0219858, 0.000976936, 0.0159135>, 0.00303428 pigment { color rgb <0.332, 0.950, 0.355> } finish { phong 0.3 } }
sphere { <-0.0218116, -0.00115762, 0.0118974>, 0.00303428 pigment { color rgb <0.332, 0.950, 0.355> } finish { phong 0.3 } }
sphere { <0.0114766, -0.0114543, 0.000958805>, 0.0029689 pigment { color rgb <0.950, 0.332, 0.490> } finish { phong 0.3 } }
sphere { <0.00894336, -0.00882706, 0.00351076>, 0.0029689 pigment { color rgb <0.950, 0.332, 0.490> } finish { phong 0.3 } }
sphere { <0.0122278, -0.00572114, 0.00692129>, 0.00303108 pigment { color rgb <0.332, 0.670, 0.950> } finish { phong 0.3 } }
sphere { <0.013112, -0.00334692, 0.00314598>, 0.00303108 pigment { color rgb <0.332, 0.670, 0.950> } finish { phong 0.3 } }
sphere { <0.0143605, 0.0189674, -0.0198699>, 0.00408918 pigment { color rgb <0.851, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.0183011, 0.0173706, -0.0154489>, 0.00408918 pigment { color rgb <0.851, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.010165, -0.00613199, 0.00478545>, 0.0042771 pigment { color rgb <0.869, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.0132449, -0.00309475, 0.00952356>, 0.0042771 pigment { color rgb <0.869, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.00635829, -0.0145773, 0.0215987>, 0.00328104 pigment { color rgb <0.332, 0.950, 0.689> } finish { phong 0.3 } }
sphere { <-0.00967061, -0.0122665, 0.0187861>, 0.00328104 pigment { color rgb <0.332, 0.950, 0.689> } finish { phong 0.3 } }
sphere { <0.00345003, -0.0187451, 0.000829979>, 0.00352398 pigment { color rgb <0.950, 0.509, 0.332> } finish { phong 0.3 } }
sphere { <0.00087944, -0.0145321, -0.00106327>, 0.00352398 pigment { color rgb <0.950, 0.509, 0.332> } finish { phong 0.3 } }
sphere { <-0.0150701, 0.0205309, -0.0157829>, 0.00360517 pigment { color rgb <0.332, 0.336, 0.950> } finish { phong 0.3 } }
sphere { <-0.0143611, 0.0213883, -0.021075>, 0.00360517 pigment { color rgb <0.332, 0.336, 0.950> } finish { phong 0.3 } }
sphere { <-0.0115701, -0.0212626, -0.0218884>, 0.00312217 pigment { color rgb <0.517, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0161447, -0.0222657, -0.021895>, 0.00312217 pigment { color rgb <0.517, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.00966094, 0.00447567, 0.00887221>, 0.00422533 pigment { color rgb <0.950, 0.332, 0.697> } finish { phong 0.3 } }
sphere { <-0.00577656, 0.0012747, 0.00502051>, 0.00422533 pigment { color rgb <0.950, 0.332, 0.697> } finish { phong 0.3 } }
sphere { <0.000461331, -0.0209982, -0.0137925>, 0.0041984 pigment { color rgb <0.332, 0.877, 0.950> } finish { phong 0.3 } }
sphere { <-0.00302108, -0.0157621, -0.0134515>, 0.0041984 pigment { color rgb <0.332, 0.877, 0.950> } finish { phong 0.3 } }
sphere { <-0.00585897, 0.00860991, 0.00433785>, 0.00311016 pigment { color rgb <0.950, 0.843, 0.332> } finish { phong 0.3 } }
sphere { <-0.010354, 0.00982893, 0.00406679>, 0.00311016 pigment { color rgb <0.950, 0.843, 0.332> } finish { phong 0.3 } }
sphere { <-0.0124964, -0.00294286, -0.00125897>, 0.00294592 pigment { color rgb <0.663, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.0153351, -0.00167033, -0.0043973>, 0.00294592 pigment { color rgb <0.663, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0197303, 0.00289786, -0.0113482>, 0.00407374 pigment { color rgb <0.332, 0.950, 0.483> } finish { phong 0.3 } }
sphere { <0.0201832, -0.00306073, -0.0100715>, 0.00407374 pigment { color rgb <0.332, 0.950, 0.483> } finish { phong 0.3 } }
sphere { <0.00793454, -0.0150579, -0.00344876>, 0.00380976 pigment { color rgb <0.950, 0.332, 0.363> } finish { phong 0.3 } }
sphere { <0.00604224, -0.00978003, -0.00234426>, 0.00380976 pigment { color rgb <0.950, 0.332, 0.363> } finish { phong 0.3 } }
sphere { <-0.0149023, -0.00463575, -0.0218218>, 0.00319897 pigment { color rgb <0.332, 0.543, 0.950> } finish { phong 0.3 } }
sphere { <-0.0186991, -0.00172773, -0.0214309>, 0.00319897 pigment { color rgb <0.332, 0.543, 0.950> } finish { phong 0.3 } }
sphere { <0.00331485, -0.0176575, 0.0153691>, 0.00410769 pigment { color rgb <0.723, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.000750976, -0.0132297, 0.018802>, 0.00410769 pigment { color rgb <0.723, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.00179897, 0.0182237, -0.00827295>, 0.00432116 pigment { color rgb <0.950, 0.332, 0.903> } finish { phong 0.3 } }
sphere { <0.00226864, 0.0149407, -0.00444031>, 0.00432116 pigment { color rgb <0.950, 0.332, 0.903> } finish { phong 0.3 } }
sphere { <-0.0211344, -0.00591743, -0.00927909>, 0.00401976 pigment { color rgb <0.332, 0.950, 0.817> } finish { phong 0.3 } }
sphere { <-0.021029, -0.00346796, -0.0147878>, 0.00401976 pigment { color rgb <0.332, 0.950, 0.817> } finish { phong 0.3 } }
sphere { <-0.0200702, 0.0206722, -0.00892625>, 0.0042802 pigment { color rgb <0.950, 0.636, 0.332> } finish { phong 0.3 } }
sphere { <-0.0209842, 0.0159166, -0.0131416>, 0.0042802 pigment { color rgb <0.950, 0.636, 0.332> } finish { phong 0.3 } }
sphere { <-0.00403975, -0.0170193, 0.0143225>, 0.00341479 pigment { color rgb <0.456, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.00261102, -0.0219256, 0.0146745>, 0.00341479 pigment { color rgb <0.456, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0158604, -0.0220642, -0.00461923>, 0.00327809 pigment { color rgb <0.389, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.013029, -0.0192555, -0.00174298>, 0.00327809 pigment { color rgb <0.389, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.00929984, 0.00256576, 0.00471379>, 0.00421658 pigment { color rgb <0.950, 0.332, 0.569> } finish { phong 0.3 } }
sphere { <0.0119914, 0.00828811, 0.00459406>, 0.00421658 pigment { color rgb <0.950, 0.332, 0.569> } finish { phong 0.3 } }
sphere { <0.0133677, 0.0121205, -0.0176944>, 0.00316661 pigment { color rgb <0.332, 0.749, 0.950> } finish { phong 0.3 } }
sphere { <0.0147557, 0.00891156, -0.0144791>, 0.00316661 pigment { color rgb <0.332, 0.749, 0.950> } finish { phong 0.3 } }
sphere { <0.00584098, -0.0186907, 0.0219431>, 0.00332621 pigment { color rgb <0.929, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.00928556, -0.0150864, 0.0217505>, 0.00332621 pigment { color rgb <0.929, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.00138654, 0.00486572, 0.0216979>, 0.00330216 pigment { color rgb <0.790, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.00615286, 0.00354203, 0.021444>, 0.00330216 pigment { color rgb <0.790, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.0127446, -0.0181464, 0.02104>, 0.00372661 pigment { color rgb <0.332, 0.950, 0.610> } finish { phong 0.3 } }
sphere { <-0.0107052, -0.0186118, 0.0158563>, 0.00372661 pigment { color rgb <0.332, 0.950, 0.610> } finish { phong 0.3 } }
sphere { <-0.0218637, 0.0136918, 0.0160759>, 0.00321518 pigment { color rgb <0.950, 0.430, 0.332> } finish { phong 0.3 } }
sphere { <-0.0173229, 0.014586, 0.0147193>, 0.00321518 pigment { color rgb <0.950, 0.430, 0.332> } finish { phong 0.3 } }
sphere { <-0.00744168, 0.0109698, 0.0212039>, 0.00382847 pigment { color rgb <0.332, 0.415, 0.950> } finish { phong 0.3 } }
sphere { <-0.0117945, 0.0113829, 0.0174809>, 0.00382847 pigment { color rgb <0.332, 0.415, 0.950> } finish { phong 0.3 } }
sphere { <-0.00907452, 0.00583251, -0.0158897>, 0.00428628 pigment { color rgb <0.595, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.00635522, 0.000970129, -0.0190991>, 0.00428628 pigment { color rgb <0.595, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0164256, -0.0186419, -0.0158726>, 0.00417474 pigment { color rgb <0.950, 0.332, 0.776> } finish { phong 0.3 } }
sphere { <-0.0210996, -0.0152304, -0.0134789>, 0.00417474 pigment { color rgb <0.950, 0.332, 0.776> } finish { phong 0.3 } }
sphere { <-0.0170062, -0.0218832, 0.00487778>, 0.003454 pigment { color rgb <0.332, 0.950, 0.944> } finish { phong 0.3 } }
sphere { <-0.021318, -0.0219441, 0.00774954>, 0.003454 pigment { color rgb <0.332, 0.950, 0.944> } finish { phong 0.3 } }
sphere { <-0.0202945, 0.0205891, 0.0177023>, 0.00430455 pigment { color rgb <0.950, 0.764, 0.332> } finish { phong 0.3 } }
sphere { <-0.0205428, 0.0204052, 0.0112529>, 0.00430455 pigment { color rgb <0.950, 0.764, 0.332> } finish { phong 0.3 } }
sphere { <0.00129722, -0.00120851, -0.0208745>, 0.00428903 pigment { color rgb <0.584, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.00222142, 0.00515794, -0.0208053>, 0.00428903 pigment { color rgb <0.584, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.00433678, 0.00408792, -0.00937055>, 0.00420044 pigment { color rgb <0.332, 0.950, 0.404> } finish { phong 0.3 } }
sphere { <-0.00781162, -0.000888471, -0.0110615>, 0.00420044 pigment { color rgb <0.332, 0.950, 0.404> } finish { phong 0.3 } }
sphere { <0.00470384, -0.0179886, 0.00855515>, 0.00315898 pigment { color rgb <0.950, 0.332, 0.441> } finish { phong 0.3 } }
sphere { <0.000944832, -0.0208117, 0.00914948>, 0.00315898 pigment { color rgb <0.950, 0.332, 0.441> } finish { phong 0.3 } }
sphere { <0.0209121, 0.00464375, -0.00293435>, 0.00404828 pigment { color rgb <0.332, 0.622, 0.950> } finish { phong 0.3 } }
sphere { <0.0198707, 0.0078452, 0.00211941>, 0.00404828 pigment { color rgb <0.332, 0.622, 0.950> } finish { phong 0.3 } }
sphere { <-0.0133922, 0.0159041, -0.00984622>, 0.00415968 pigment { color rgb <0.802, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.00987661, 0.0207514, -0.00809247>, 0.00415968 pigment { color rgb <0.802, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.0166777, -0.015139, 0.0214853>, 0.00353025 pigment { color rgb <0.918, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.02103, -0.0127636, 0.0196264>, 0.00353025 pigment { color rgb <0.918, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.00625475, -0.0216037, 0.0208849>, 0.00378433 pigment { color rgb <0.332, 0.950, 0.738> } finish { phong 0.3 } }
sphere { <-0.000728639, -0.0204038, 0.0213798>, 0.00378433 pigment { color rgb <0.332, 0.950, 0.738> } finish { phong 0.3 } }
sphere { <-0.0124044, 0.00879725, -0.0218824>, 0.00332756 pigment { color rgb <0.950, 0.558, 0.332> } finish { phong 0.3 } }
sphere { <-0.0133243, 0.00389841, -0.0216204>, 0.00332756 pigment { color rgb <0.950, 0.558, 0.332> } finish { phong 0.3 } }
sphere { <0.0178058, 0.000844784, 0.00273343>, 0.00327703 pigment { color rgb <0.377, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0209178, -0.00261786, 0.00431077>, 0.00327703 pigment { color rgb <0.377, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0154301, 0.00328062, 0.00892321>, 0.00331873 pigment { color rgb <0.468, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.0149665, -0.00150901, 0.0101983>, 0.00331873 pigment { color rgb <0.468, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.00704032, -0.00296474, -0.016757>, 0.00342023 pigment { color rgb <0.950, 0.332, 0.648> } finish { phong 0.3 } }
sphere { <0.0110545, -0.00580471, -0.0152937>, 0.00342023 pigment { color rgb <0.950, 0.332, 0.648> } finish { phong 0.3 } }
sphere { <0.0151802, -0.0121383, 0.0152718>, 0.00362925 pigment { color rgb <0.332, 0.828, 0.950> } finish { phong 0.3 } }
sphere { <0.0163098, -0.0147013, 0.0106038>, 0.00362925 pigment { color rgb <0.332, 0.828, 0.950> } finish { phong 0.3 } }
sphere { <0.0134521, 0.0199191, 0.0191547>, 0.00405749 pigment { color rgb <0.950, 0.892, 0.332> } finish { phong 0.3 } }
sphere { <0.0094348, 0.0207751, 0.0146634>, 0.00405749 pigment { color rgb <0.950, 0.892, 0.332> } finish { phong 0.3 } }
sphere { <0.0112352, 4.49394e-05, -0.002367>, 0.00376095 pigment { color rgb <0.711, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.014832, -0.00399878, -0.00395972>, 0.00376095 pigment { color rgb <0.711, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.0154922, 0.000475594, 0.0206666>, 0.00307946 pigment { color rgb <0.332, 0.950, 0.531> } finish { phong 0.3 } }
sphere { <-0.0141063, -0.00148073, 0.0167183>, 0.00307946 pigment { color rgb <0.332, 0.950, 0.531> } finish { phong 0.3 } }
sphere { <0.018066, 0.00951888, 0.0105788>, 0.00365801 pigment { color rgb <0.950, 0.351, 0.332> } finish { phong 0.3 } }
sphere { <0.0213429, 0.0134189, 0.00853942>, 0.00365801 pigment { color rgb <0.950, 0.351, 0.332> } finish { phong 0.3 } }
sphere { <0.00975752, -0.0222065, -0.00604429>, 0.0031169 pigment { color rgb <0.332, 0.494, 0.950> } finish { phong 0.3 } }
sphere { <0.012554, -0.0222139, -0.0097911>, 0.0031169 pigment { color rgb <0.332, 0.494, 0.950> } finish { phong 0.3 } }
sphere { <0.00913586, -0.0169709, -0.0209853>, 0.0041682 pigment { color rgb <0.674, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.0119475, -0.0113952, -0.0206738>, 0.0041682 pigment { color rgb <0.674, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0213299, -0.0216368, -0.008634>, 0.00375667 pigment { color rgb <0.950, 0.332, 0.854> } finish { phong 0.3 } }
sphere { <-0.0166429, -0.0185347, -0.00823101>, 0.00375667 pigment { color rgb <0.950, 0.332, 0.854> } finish { phong 0.3 } }
sphere { <0.00998788, -0.0172756, 0.0123561>, 0.00360923 pigment { color rgb <0.332, 0.950, 0.865> } finish { phong 0.3 } }
sphere { <0.00972918, -0.0125343, 0.00975544>, 0.00360923 pigment { color rgb <0.332, 0.950, 0.865> } finish { phong 0.3 } }
sphere { <-0.0217547, -0.00713928, -0.00230062>, 0.00295667 pigment { color rgb <0.950, 0.685, 0.332> } finish { phong 0.3 } }
sphere { <-0.0200395, -0.0105215, -0.00460022>, 0.00295667 pigment { color rgb <0.950, 0.685, 0.332> } finish { phong 0.3 } }
sphere { <0.00421378, 0.00679362, 0.0161517>, 0.00303229 pigment { color rgb <0.505, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.00868268, 0.00594679, 0.0161404>, 0.00303229 pigment { color rgb <0.505, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.00998474, 0.0130704, -0.00136382>, 0.00349842 pigment { color rgb <0.340, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.00618064, 0.00962258, -0.000278005>, 0.00349842 pigment { color rgb <0.340, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.00564033, -0.00511132, 0.00980938>, 0.00428633 pigment { color rgb <0.950, 0.332, 0.520> } finish { phong 0.3 } }
sphere { <0.00189647, -0.00123537, 0.0063024>, 0.00428633 pigment { color rgb <0.950, 0.332, 0.520> } finish { phong 0.3 } }
sphere { <0.0123614, 0.00518691, -0.008457>, 0.00418211 pigment { color rgb <0.332, 0.701, 0.950> } finish { phong 0.3 } }
sphere { <0.00969181, -0.000273719, -0.0100086>, 0.00418211 pigment { color rgb <0.332, 0.701, 0.950> } finish { phong 0.3 } }
sphere { <-0.0140558, -0.0107527, 0.0138385>, 0.00322681 pigment { color rgb <0.881, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.016099, -0.0146842, 0.0157868>, 0.00322681 pigment { color rgb <0.881, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0140718, 0.00799532, -0.00604639>, 0.00366336 pigment { color rgb <0.839, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.00980284, 0.00945159, -0.00918499>, 0.00366336 pigment { color rgb <0.839, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.00811646, -0.0147588, -0.00756347>, 0.00372266 pigment { color rgb <0.332, 0.950, 0.659> } finish { phong 0.3 } }
sphere { <-0.00331962, -0.0169169, -0.00568898>, 0.00372266 pigment { color rgb <0.332, 0.950, 0.659> } finish { phong 0.3 } }
sphere { <-0.0220314, -0.0210534, -0.0219749>, 0.00307512 pigment { color rgb <0.950, 0.479, 0.332> } finish { phong 0.3 } }
sphere { <-0.02209, -0.0223015, -0.0175347>, 0.00307512 pigment { color rgb <0.950, 0.479, 0.332> } finish { phong 0.3 } }
sphere { <0.021111, -0.0156954, -0.00268012>, 0.0040108 pigment { color rgb <0.332, 0.366, 0.950> } finish { phong 0.3 } }
sphere { <0.0211644, -0.0207026, 0.000654444>, 0.0040108 pigment { color rgb <0.332, 0.366, 0.950> } finish { phong 0.3 } }
sphere { <-0.0155973, 0.0210085, -0.00176358>, 0.00388554 pigment { color rgb <0.547, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0141829, 0.0153564, -0.00191427>, 0.00388554 pigment { color rgb <0.547, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.0218354, -0.0219545, -0.00648529>, 0.00341776 pigment { color rgb <0.950, 0.332, 0.727> } finish { phong 0.3 } }
sphere { <0.0195167, -0.0219218, -0.0110575>, 0.00341776 pigment { color rgb <0.950, 0.332, 0.727> } finish { phong 0.3 } }
sphere { <0.00792528, -0.0171518, -0.0125302>, 0.00431554 pigment { color rgb <0.332, 0.907, 0.950> } finish { phong 0.3 } }
sphere { <0.00825083, -0.0111181, -0.0102082>, 0.00431554 pigment { color rgb <0.332, 0.907, 0.950> } finish { phong 0.3 } }
sphere { <0.0218284, 0.00507026, -0.0201268>, 0.00323442 pigment { color rgb <0.950, 0.813, 0.332> } finish { phong 0.3 } }
sphere { <0.020673, 0.000748329, -0.0182495>, 0.00323442 pigment { color rgb <0.950, 0.813, 0.332> } finish { phong 0.3 } }
sphere { <-0.0184393, 0.0148363, 0.0218323>, 0.00310377 pigment { color rgb <0.633, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.0219096, 0.0117354, 0.0219619>, 0.00310377 pigment { color rgb <0.633, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.00417058, -0.0221514, -0.00803525>, 0.00322743 pigment { color rgb <0.332, 0.950, 0.452> } finish { phong 0.3 } }
sphere { <0.000980429, -0.0221049, -0.00439416>, 0.00322743 pigment { color rgb <0.332, 0.950, 0.452> } finish { phong 0.3 } }
sphere { <-0.0143812, 0.0147718, -0.0213752>, 0.00353203 pigment { color rgb <0.950, 0.332, 0.393> } finish { phong 0.3 } }
sphere { <-0.00938193, 0.0165135, -0.0215829>, 0.00353203 pigment { color rgb <0.950, 0.332, 0.393> } finish { phong 0.3 } }
sphere { <-0.00155646, 0.00726698, 0.0147343>, 0.0030587 pigment { color rgb <0.332, 0.573, 0.950> } finish { phong 0.3 } }
sphere { <-0.00610486, 0.00776752, 0.0144>, 0.0030587 pigment { color rgb <0.332, 0.573, 0.950> } finish { phong 0.3 } }
sphere { <0.00227506, 0.000397095, 0.0139409>, 0.0034662 pigment { color rgb <0.753, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.000731079, -0.00430739, 0.0155273>, 0.0034662 pigment { color rgb <0.753, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0206246, -0.0193133, 0.0200748>, 0.00432381 pigment { color rgb <0.950, 0.332, 0.933> } finish { phong 0.3 } }
sphere { <-0.0208404, -0.0128772, 0.020846>, 0.00432381 pigment { color rgb <0.950, 0.332, 0.933> } finish { phong 0.3 } }
sphere { <0.0079237, -0.00311504, 0.01728>, 0.004052 pigment { color rgb <0.332, 0.950, 0.787> } finish { phong 0.3 } }
sphere { <0.00834038, -0.00911325, 0.0163913>, 0.004052 pigment { color rgb <0.332, 0.950, 0.787> } finish { phong 0.3 } }
sphere { <-0.0207667, -0.00681991, 0.00773627>, 0.00435657 pigment { color rgb <0.950, 0.606, 0.332> } finish { phong 0.3 } }
sphere { <-0.0190767, -0.00263737, 0.0030082>, 0.00435657 pigment { color rgb <0.950, 0.606, 0.332> } finish { phong 0.3 } }
sphere { <0.0122375, 0.0134716, -0.00861775>, 0.00410916 pigment { color rgb <0.426, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.00858576, 0.0184149, -0.00908744>, 0.00410916 pigment { color rgb <0.426, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.00381731, -0.0117069, 0.006086>, 0.00364419 pigment { color rgb <0.419, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.000317147, -0.0152523, 0.00562066>, 0.00364419 pigment { color rgb <0.419, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.00162506, 0.0211342, 0.0146703>, 0.0037988 pigment { color rgb <0.950, 0.332, 0.599> } finish { phong 0.3 } }
sphere { <-0.00486285, 0.0208367, 0.00999083>, 0.0037988 pigment { color rgb <0.950, 0.332, 0.599> } finish { phong 0.3 } }
sphere { <0.0206184, -0.0105924, -0.0158205>, 0.00365351 pigment { color rgb <0.332, 0.779, 0.950> } finish { phong 0.3 } }
sphere { <0.0213743, -0.0156386, -0.0138211>, 0.00365351 pigment { color rgb <0.332, 0.779, 0.950> } finish { phong 0.3 } }
sphere { <-0.00176092, -0.00237496, -3.19415e-05>, 0.00323823 pigment { color rgb <0.950, 0.940, 0.332> } finish { phong 0.3 } }
sphere { <0.0015073, -0.00588254, 0.000748692>, 0.00323823 pigment { color rgb <0.950, 0.940, 0.332> } finish { phong 0.3 } }
sphere { <0.0210648, 0.012, -0.00602862>, 0.00393611 pigment { color rgb <0.760, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0210646, 0.0107777, -0.0118049>, 0.00393611 pigment { color rgb <0.760, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0213563, -0.00560876, -0.0212346>, 0.00383727 pigment { color rgb <0.332, 0.950, 0.580> } finish { phong 0.3 } }
sphere { <0.0158293, -0.00447076, -0.0201001>, 0.00383727 pigment { color rgb <0.332, 0.950, 0.580> } finish { phong 0.3 } }
sphere { <-0.0111741, -0.022072, -0.00994439>, 0.00329345 pigment { color rgb <0.950, 0.400, 0.332> } finish { phong 0.3 } }
sphere { <-0.00630433, -0.0212576, -0.00977944>, 0.00329345 pigment { color rgb <0.950, 0.400, 0.332> } finish { phong 0.3 } }
sphere { <0.0111455, -0.0207457, 0.0181564>, 0.00384673 pigment { color rgb <0.332, 0.445, 0.950> } finish { phong 0.3 } }
sphere { <0.015973, -0.0206343, 0.0149978>, 0.00384673 pigment { color rgb <0.332, 0.445, 0.950> } finish { phong 0.3 } }
sphere { <0.00338847, 0.0204015, 0.0208007>, 0.00406778 pigment { color rgb <0.626, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <4.63304e-05, 0.0152983, 0.0209336>, 0.00406778 pigment { color rgb <0.626, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0215056, -0.0165608, -0.00346038>, 0.00355835 pigment { color rgb <0.950, 0.332, 0.806> } finish { phong 0.3 } }
sphere { <-0.0169245, -0.0181767, -0.00124884>, 0.00355835 pigment { color rgb <0.950, 0.332, 0.806> } finish { phong 0.3 } }
sphere { <0.0017992, 0.00358497, -0.0010251>, 0.00303145 pigment { color rgb <0.332, 0.950, 0.914> } finish { phong 0.3 } }
sphere { <-0.000818062, 0.00566453, 0.00205745>, 0.00303145 pigment { color rgb <0.332, 0.950, 0.914> } finish { phong 0.3 } }
sphere { <0.00836377, 0.0185403, 0.00393238>, 0.00379548 pigment { color rgb <0.950, 0.734, 0.332> } finish { phong 0.3 } }
sphere { <0.00809876, 0.0203809, -0.00144857>, 0.00379548 pigment { color rgb <0.950, 0.734, 0.332> } finish { phong 0.3 } }
sphere { <-0.00411242, 0.0108714, -0.0207294>, 0.00425909 pigment { color rgb <0.554, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.00166757, 0.00995503, -0.0148987>, 0.00425909 pigment { color rgb <0.554, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.012445, 0.020346, 0.00484143>, 0.00337469 pigment { color rgb <0.332, 0.950, 0.374> } finish { phong 0.3 } }
sphere { <-0.0137129, 0.0154716, 0.00534756>, 0.00337469 pigment { color rgb <0.332, 0.950, 0.374> } finish { phong 0.3 } }
sphere { <-0.00643441, 0.0201173, -0.0155612>, 0.00424915 pigment { color rgb <0.950, 0.332, 0.472> } finish { phong 0.3 } }
sphere { <-0.000120122, 0.0204582, -0.01636>, 0.00424915 pigment { color rgb <0.950, 0.332, 0.472> } finish { phong 0.3 } }
sphere { <0.00552761, -0.0117987, -0.0171819>, 0.00336735 pigment { color rgb <0.332, 0.652, 0.950> } finish { phong 0.3 } }
sphere { <0.00483993, -0.00933012, -0.0215346>, 0.00336735 pigment { color rgb <0.332, 0.652, 0.950> } finish { phong 0.3 } }
sphere { <-0.0043404, -0.00990976, -0.00270507>, 0.00368031 pigment { color rgb <0.832, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.00980522, -0.0100609, -0.00193793>, 0.00368031 pigment { color rgb <0.832, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.000869592, -0.0113386, -0.0075749>, 0.00369915 pigment { color rgb <0.888, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.00328554, -0.00868468, -0.0101205>, 0.00369915 pigment { color rgb <0.888, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0154198, 0.0169679, 0.00571302>, 0.0036505 pigment { color rgb <0.332, 0.950, 0.708> } finish { phong 0.3 } }
sphere { <0.014456, 0.0158577, 0.0109877>, 0.0036505 pigment { color rgb <0.332, 0.950, 0.708> } finish { phong 0.3 } }
sphere { <0.00883653, -0.0164012, 0.00353641>, 0.00324677 pigment { color rgb <0.950, 0.527, 0.332> } finish { phong 0.3 } }
sphere { <0.0112868, -0.0193522, 0.00653744>, 0.00324677 pigment { color rgb <0.950, 0.527, 0.332> } finish { phong 0.3 } }
sphere { <-0.0210323, 0.0175565, 0.00233696>, 0.00401989 pigment { color rgb <0.347, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.0211495, 0.012291, 0.00527294>, 0.00401989 pigment { color rgb <0.347, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.00907727, 0.0129992, 0.0157021>, 0.00405469 pigment { color rgb <0.498, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.00695464, 0.011036, 0.021053>, 0.00405469 pigment { color rgb <0.498, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.00235567, -0.00177625, 0.0217614>, 0.00324209 pigment { color rgb <0.950, 0.332, 0.678> } finish { phong 0.3 } }
sphere { <0.00267006, -0.00662913, 0.0217321>, 0.00324209 pigment { color rgb <0.950, 0.332, 0.678> } finish { phong 0.3 } }
sphere { <0.0128172, 0.00267233, -0.0163779>, 0.0036405 pigment { color rgb <0.332, 0.858, 0.950> } finish { phong 0.3 } }
sphere { <0.0100236, 0.00547657, -0.0201398>, 0.0036405 pigment { color rgb <0.332, 0.858, 0.950> } finish { phong 0.3 } }
sphere { <-0.0212525, -0.0145588, 0.0110276>, 0.00356468 pigment { color rgb <0.950, 0.862, 0.332> } finish { phong 0.3 } }
sphere { <-0.0168416, -0.01742, 0.0100537>, 0.00356468 pigment { color rgb <0.950, 0.862, 0.332> } finish { phong 0.3 } }
sphere { <0.0220192, -0.00228644, -0.00259956>, 0.00298253 pigment { color rgb <0.681, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.022018, -0.00656162, -0.00391778>, 0.00298253 pigment { color rgb <0.681, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0148323, -0.0200991, -0.0163337>, 0.00423007 pigment { color rgb <0.332, 0.950, 0.501> } finish { phong 0.3 } }
sphere { <0.0203331, -0.0211166, -0.019328>, 0.00423007 pigment { color rgb <0.332, 0.950, 0.501> } finish { phong 0.3 } }
sphere { <-0.00409274, -0.0098463, -0.0199876>, 0.00434173 pigment { color rgb <0.950, 0.332, 0.344> } finish { phong 0.3 } }
sphere { <-0.00669556, -0.0157561, -0.0208322>, 0.00434173 pigment { color rgb <0.950, 0.332, 0.344> } finish { phong 0.3 } }
sphere { <0.0211016, -0.00487203, 0.0112267>, 0.003984 pigment { color rgb <0.332, 0.524, 0.950> } finish { phong 0.3 } }
sphere { <0.0211234, 0.000916246, 0.0127126>, 0.003984 pigment { color rgb <0.332, 0.524, 0.950> } finish { phong 0.3 } }
sphere { <-0.0061312, -0.0220031, 0.00895537>, 0.00324789 pigment { color rgb <0.704, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.00996777, -0.0220007, 0.00595278>, 0.00324789 pigment { color rgb <0.704, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.0174669, -0.0165012, -0.00856553>, 0.00297682 pigment { color rgb <0.950, 0.332, 0.885> } finish { phong 0.3 } }
sphere { <0.0131499, -0.0160237, -0.00752923>, 0.00297682 pigment { color rgb <0.950, 0.332, 0.885> } finish { phong 0.3 } }
sphere { <0.0133385, 0.00234421, 0.014873>, 0.00307511 pigment { color rgb <0.332, 0.950, 0.835> } finish { phong 0.3 } }
sphere { <0.00989632, 0.00188, 0.0118377>, 0.00307511 pigment { color rgb <0.332, 0.950, 0.835> } finish { phong 0.3 } }
sphere { <-0.00266724, -0.00907579, 0.00431609>, 0.00331334 pigment { color rgb <0.950, 0.655, 0.332> } finish { phong 0.3 } }
sphere { <-0.00622196, -0.0125486, 0.00424583>, 0.00331334 pigment { color rgb <0.950, 0.655, 0.332> } finish { phong 0.3 } }
sphere { <0.0216284, 0.0113139, -0.018962>, 0.00312294 pigment { color rgb <0.475, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0194299, 0.0142484, -0.0218773>, 0.00312294 pigment { color rgb <0.475, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0193634, 0.0149697, 0.0205819>, 0.00369972 pigment { color rgb <0.370, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.0162287, 0.011724, 0.0173512>, 0.00369972 pigment { color rgb <0.370, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.0168194, -0.0220006, 0.0217379>, 0.00343013 pigment { color rgb <0.950, 0.332, 0.550> } finish { phong 0.3 } }
sphere { <0.0217542, -0.0216546, 0.0203233>, 0.00343013 pigment { color rgb <0.950, 0.332, 0.550> } finish { phong 0.3 } }
sphere { <0.0129847, 0.000722863, 0.021382>, 0.00375673 pigment { color rgb <0.332, 0.731, 0.950> } finish { phong 0.3 } }
sphere { <0.0129979, 0.0063575, 0.0213115>, 0.00375673 pigment { color rgb <0.332, 0.731, 0.950> } finish { phong 0.3 } }
sphere { <-0.0206982, -0.00835618, -0.0212698>, 0.00390586 pigment { color rgb <0.911, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0212512, -0.0141882, -0.0211848>, 0.00390586 pigment { color rgb <0.911, 0.950, 0.332> } finish { phong 0.3 } }
polygon { 5, <-0.025, 0.00025, -0.025>, <-0.025, 0.00025, 0.025>, <-0.025, 0.03775, 0.025>, <-0.025, 0.03775, -0.025>, <-0.025, 0.00025, -0.025> pigment { color rgbt <0.55, 0.65, 0.8, 0.85> } no_shadow }
cylinder { <-0.025, 0.00025, -0.025>, <-0.025, 0.00025, 0.025>, 0.000249653 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <-0.025, 0.00025, 0.025>, <-0.025, 0.03775, 0.025>, 0.000249653 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <-0.025, 0.03775, 0.025>, <-0.025, 0.03775, -0.025>, 0.000249653 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <-0.025, 0.03775, -0.025>, <-0.025, 0.00025, -0.025>, 0.000249653 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
polygon { 5, <0.025, 0.03775, -0.025>, <0.025, 0.03775, 0.025>, <0.025, 0.00025, 0.025>, <0.025, 0.00025, -0.025>, <0.025, 0.03775, -0.025> pigment { color rgbt <0.55, 0.65, 0.8, 0.85> } no_shadow }
cylinder { <0.025, 0.03775, -0.025>, <0.025, 0.03775, 0.025>, 0.000249653 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <0.025, 0.03775, 0.025>, <0.025, 0.00025, 0.025>, 0.000249653 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <0.025, 0.00025, 0.025>, <0.025, 0.00025, -0.025>, 0.000249653 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <0.025, 0.00025, -0.025>, <0.025, 0.03775, -0.025>, 0.000249653 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
polygon { 5, <-0.025, 0.00025, 0.025>, <0.025, 0.00025, 0.025>, <0.025, 0.03775, 0.025>, <-0.025, 0.03775, 0.025>, <-0.025, 0.00025, 0.025> pigment { color rgbt <0.55, 0.65, 0.8, 0.85> } no_shadow }
cylinder { <-0.025, 0.00025, 0.025>, <0.025, 0.00025, 0.025>, 0.000249653 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <0.025, 0.00025, 0.025>, <0.025, 0.03775, 0.025>, 0.000249653 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <0.025, 0.03775, 0.025>, <-0.025, 0.03775, 0.025>, 0.000249653 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <-0.025, 0.03775, 0.025>, <-0.025, 0.00025, 0.025>, 0.000249653 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
polygon { 5, <-0.025, 0.0247032, 0.025>, <0.025, 0.0247032, 0.025>, <0.025, 0.0247032, -0.025>, <-0.025, 0.0247032, -0.025>, <-0.025, 0.0247032, 0.025> pigment { color rgbt <0.55, 0.65, 0.8, 0.85> } no_shadow }
cylinder { <-0.025, 0.0247032, 0.025>, <0.025, 0.0247032, 0.025>, 0.000249653 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <0.025, 0.0247032, 0.025>, <0.025, 0.0247032, -0.025>, 0.000249653 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <0.025, 0.0247032, -0.025>, <-0.025, 0.0247032, -0.025>, 0.000249653 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <-0.025, 0.0247032, -0.025>, <-0.025, 0.0247032, 0.025>, 0.000249653 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
polygon { 5, <0.025, 0.00025, 0.025>, <0.047544, 0.00025, 0.025>, <0.047544, 0.00025, -0.025>, <0.025, 0.00025, -0.025>, <0.025, 0.00025, 0.025> pigment { color rgbt <0.55, 0.65, 0.8, 0.85> } no_shadow }
cylinder { <0.025, 0.00025, 0.025>, <0.047544, 0.00025, 0.025>, 0.000249653 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <0.047544, 0.00025, 0.025>, <0.047544, 0.00025, -0.025>, 0.000249653 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <0.047544, 0.00025, -0.025>, <0.025, 0.00025, -0.025>, 0.000249653 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <0.025, 0.00025, -0.025>, <0.025, 0.00025, 0.025>, 0.000249653 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
polygon { 5, <-0.025, -0.02525, -0.025>, <-0.025, -0.02525, 0.025>, <-0.025, -0.00025, 0.025>, <-0.025, -0.00025, -0.025>, <-0.025, -0.02525, -0.025> pigment { color rgbt <0.55, 0.65, 0.8, 0.85> } no_shadow }
cylinder { <-0.025, -0.02525, -0.025>, <-0.025, -0.02525, 0.025>, 0.000249653 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <-0.025, -0.02525, 0.025>, <-0.025, -0.00025, 0.025>, 0.000249653 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <-0.025, -0.00025, 0.025>, <-0.025, -0.00025, -0.025>, 0.000249653 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <-0.025, -0.00025, -0.025>, <-0.025, -0.02525, -0.025>, 0.000249653 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
polygon { 5, <0.025, -0.00025, -0.025>, <0.025, -0.00025, 0.025>, <0.025, -0.02525, 0.025>, <0.025, -0.02525, -0.025>, <0.025, -0.00025, -0.025> pigment { color rgbt <0.55, 0.65, 0.8, 0.85> } no_shadow }
cylinder { <0.025, -0.00025, -0.025>, <0.025, -0.00025, 0.025>, 0.000249653 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <0.025, -0.00025, 0.025>, <0.025, -0.02525, 0.025>, 0.000249653 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <0.025, -0.02525, 0.025>, <0.025, -0.02525, -0.025>, 0.000249653 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <0.025, -0.02525, -0.025>, <0.025, -0.00025, -0.025>, 0.000249653 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
polygon { 5, <-0.025, -0.02525, 0.025>, <0.025, -0.02525, 0.025>, <0.025, -0.00025, 0.025>, <-0.025, -0.00025, 0.025>, <-0.025, -0.02525, 0.025> pigment { color rgbt <0.55, 0.65, 0.8, 0.85> } no_shadow }
cylinder { <-0.025, -0.02525, 0.025>, <0.025, -0.02525, 0.025>, 0.000249653 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <0.025, -0.02525, 0.025>, <0.025, -0.00025, 0.025>, 0.000249653 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <0.025, -0.00025, 0.025>, <-0.025, -0.00025, 0.025>, 0.000249653 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <-0.025, -0.00025, 0.025>, <-0.025, -0.02525, 0.025>, 0.000249653 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
polygon { 5, <-0.025, -0.02525, -0.025>, <0.025, -0.02525, -0.025>, <0.025, -0.02525, 0.025>, <-0.025, -0.02525, 0.025>, <-0.025, -0.02525, -0.025> pigment { color rgbt <0.55, 0.65, 0.8, 0.85> } no_shadow }
cylinder { <-0.025, -0.02525, -0.025>, <0.025, -0.02525, -0.025>, 0.000249653 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <0.025, -0.02525, -0.025>, <0.025, -0.02525, 0.025>, 0.000249653 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <0.025, -0.02525, 0.025>, <-0.025, -0.02525, 0.025>, 0.000249653 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <-0.025, -0.02525, 0.025>, <-0.025, -0.02525, -0.025>, 0.000249653 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
polygon { 5, <-0.047544, -0.00025, -0.025>, <-0.025, -0.00025, -0.025>, <-0.025, -0.00025, 0.025>, <-0.047544, -0.00025, 0.025>, <-0.047544, -0.00025, -0.025> pigment { color rgbt <0.55, 0.65, 0.8, 0.85> } no_shadow }
cylinder { <-0.047544, -0.00025, -0.025>, <-0.025, -0.00025, -0.025>, 0.000249653 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <-0.025, -0.00025, -0.025>, <-0.025, -0.00025, 0.025>, 0.000249653 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <-0.025, -0.00025, 0.025>, <-0.047544, -0.00025, 0.025>, 0.000249653 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <-0.047544, -0.00025, 0.025>, <-0.047544, -0.00025, -0.025>, 0.000249653 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
