// Written by shearbox (report/povray_snapshot.cpp): the packing, spheres coloured by body.
#version 3.7;
global_settings { assumed_gamma 1.0 }
background { color rgb <1, 1, 1> }
camera { location <0.0710434, 0.0662733, -0.109268> look_at <0, 0.00615961, 2.96615e-05> right x*640/480 angle 40 }
light_source { <0.124827, 0.38064, -0.18721> color rgb <1, 1, 1> }
light_source { <0.0710434, 0.0662733, -0.109268> color rgb <0.4, 0.4, 0.4> shadowless }
sphere { <-0.00151586, -0.0103037, 0.0115729>, 0.0042154 pigment { color rgb <0.950, 0.332, 0.332> } finish { phong 0.3 } }
sphere { <-0.00737049, -0.00812856, 0.0125597>, 0.0042154 pigment { color rgb <0.950, 0.332, 0.332> } finish { phong 0.3 } }
sphere { <-0.0112007, 0.00426453, 0.0162839>, 0.00355489 pigment { color rgb <0.332, 0.513, 0.950> } finish { phong 0.3 } }
sphere { <-0.0104634, 0.00443709, 0.0215622>, 0.00355489 pigment { color rgb <0.332, 0.513, 0.950> } finish { phong 0.3 } }
sphere { <-0.0221392, -0.0198546, 0.00194423>, 0.00296265 pigment { color rgb <0.693, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0219319, -0.0160526, 0.00423556>, 0.00296265 pigment { color rgb <0.693, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.0208154, 0.00588092, 0.0195359>, 0.00434343 pigment { color rgb <0.950, 0.332, 0.873> } finish { phong 0.3 } }
sphere { <0.0207578, -0.000519775, 0.0207504>, 0.00434343 pigment { color rgb <0.950, 0.332, 0.873> } finish { phong 0.3 } }
sphere { <0.0162427, 0.00768358, -0.0210342>, 0.00307948 pigment { color rgb <0.332, 0.950, 0.847> } finish { phong 0.3 } }
sphere { <0.016214, 0.0031633, -0.0219847>, 0.00307948 pigment { color rgb <0.332, 0.950, 0.847> } finish { phong 0.3 } }
sphere { <-0.00862041, -0.0207795, -0.0158107>, 0.00340255 pigment { color rgb <0.950, 0.667, 0.332> } finish { phong 0.3 } }
sphere { <-0.0102078, -0.0163256, -0.0138893>, 0.00340255 pigment { color rgb <0.950, 0.667, 0.332> } finish { phong 0.3 } }
sphere { <-0.0156778, 0.00152513, -0.00960769>, 0.00317819 pigment { color rgb <0.486, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.020409, 0.00123887, -0.00909668>, 0.00317819 pigment { color rgb <0.486, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.00522739, 0.0146075, 0.0148033>, 0.004052 pigment { color rgb <0.359, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.00883606, 0.0127756, 0.0102686>, 0.004052 pigment { color rgb <0.359, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.0159067, -0.0170588, 0.00335675>, 0.0032832 pigment { color rgb <0.950, 0.332, 0.539> } finish { phong 0.3 } }
sphere { <0.0175617, -0.0202332, 0.00673876>, 0.0032832 pigment { color rgb <0.950, 0.332, 0.539> } finish { phong 0.3 } }
sphere { <-0.00802434, 0.00521645, -0.00193855>, 0.00431587 pigment { color rgb <0.332, 0.719, 0.950> } finish { phong 0.3 } }
sphere { <-0.00719075, 0.0116305, -0.00221245>, 0.00431587 pigment { color rgb <0.332, 0.719, 0.950> } finish { phong 0.3 } }
sphere { <0.000612083, 0.0163215, 0.00855087>, 0.00350364 pigment { color rgb <0.899, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.00336907, 0.0164418, 0.0130235>, 0.00350364 pigment { color rgb <0.899, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0210667, -0.00364803, 0.0210638>, 0.00403663 pigment { color rgb <0.820, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.0192078, -0.00622639, 0.0159102>, 0.00403663 pigment { color rgb <0.820, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0172496, 0.0166925, -0.00138764>, 0.00369002 pigment { color rgb <0.332, 0.950, 0.640> } finish { phong 0.3 } }
sphere { <0.0174392, 0.01887, -0.00647284>, 0.00369002 pigment { color rgb <0.332, 0.950, 0.640> } finish { phong 0.3 } }
sphere { <-0.0169817, 0.00327616, 0.0120528>, 0.00373565 pigment { color rgb <0.950, 0.460, 0.332> } finish { phong 0.3 } }
sphere { <-0.0187648, 0.00796768, 0.0145446>, 0.00373565 pigment { color rgb <0.950, 0.460, 0.332> } finish { phong 0.3 } }
sphere { <0.00551565, 0.0145559, -0.0154703>, 0.00395942 pigment { color rgb <0.332, 0.385, 0.950> } finish { phong 0.3 } }
sphere { <0.00721135, 0.0133968, -0.021043>, 0.00395942 pigment { color rgb <0.332, 0.385, 0.950> } finish { phong 0.3 } }
sphere { <-0.0213216, 0.00883896, -0.00824301>, 0.00368202 pigment { color rgb <0.565, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0213206, 0.0136547, -0.0055388>, 0.00368202 pigment { color rgb <0.565, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0213802, 0.00796981, -0.00101424>, 0.00363879 pigment { color rgb <0.950, 0.332, 0.745> } finish { phong 0.3 } }
sphere { <-0.0211921, 0.00270423, -0.00243904>, 0.00363879 pigment { color rgb <0.950, 0.332, 0.745> } finish { phong 0.3 } }
sphere { <-0.0140349, -0.000518944, -0.0163346>, 0.00404225 pigment { color rgb <0.332, 0.926, 0.950> } finish { phong 0.3 } }
sphere { <-0.0135751, -0.00616551, -0.0141738>, 0.00404225 pigment { color rgb <0.332, 0.926, 0.950> } finish { phong 0.3 } }
sphere { <-0.0148139, -0.00752707, -0.00625674>, 0.00322326 pigment { color rgb <0.950, 0.794, 0.332> } finish { phong 0.3 } }
sphere { <-0.0144254, -0.0123458, -0.00632745>, 0.00322326 pigment { color rgb <0.950, 0.794, 0.332> } finish { phong 0.3 } }
sphere { <0.0210913, -0.0124015, 0.00542416>, 0.00415815 pigment { color rgb <0.614, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0178996, -0.00878853, 0.00146656>, 0.00415815 pigment { color rgb <0.614, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.0199254, 0.00759418, -0.0189744>, 0.00417473 pigment { color rgb <0.332, 0.950, 0.434> } finish { phong 0.3 } }
sphere { <-0.0156189, 0.0104041, -0.0154006>, 0.00417473 pigment { color rgb <0.332, 0.950, 0.434> } finish { phong 0.3 } }
sphere { <0.00258582, -0.0212367, -0.0212758>, 0.00388923 pigment { color rgb <0.950, 0.332, 0.411> } finish { phong 0.3 } }
sphere { <0.0012651, -0.0155543, -0.0212957>, 0.00388923 pigment { color rgb <0.950, 0.332, 0.411> } finish { phong 0.3 } }
sphere { <-0.0118298, 0.0196832, 0.0145119>, 0.00428298 pigment { color rgb <0.332, 0.592, 0.950> } finish { phong 0.3 } }
sphere { <-0.0103638, 0.0186911, 0.0206876>, 0.00428298 pigment { color rgb <0.332, 0.592, 0.950> } finish { phong 0.3 } }
sphere { <-0.0117481, -0.0101194, -0.0216843>, 0.00340536 pigment { color rgb <0.772, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0141605, -0.0146218, -0.021682>, 0.00340536 pigment { color rgb <0.772, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0173882, -0.0112389, 0.00167687>, 0.00418888 pigment { color rgb <0.948, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.0129344, -0.0148618, 0.00422994>, 0.00418888 pigment { color rgb <0.948, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0154197, -0.00451941, 0.0164499>, 0.00376562 pigment { color rgb <0.332, 0.950, 0.768> } finish { phong 0.3 } }
sphere { <0.0137529, -0.00679202, 0.021345>, 0.00376562 pigment { color rgb <0.332, 0.950, 0.768> } finish { phong 0.3 } }
sphere { <-0.0107291, -0.0217232, -0.00226462>, 0.00352776 pigment { color rgb <0.950, 0.588, 0.332> } finish { phong 0.3 } }
sphere { <-0.00612753, -0.0217231, 0.000348193>, 0.00352776 pigment { color rgb <0.950, 0.588, 0.332> } finish { phong 0.3 } }
sphere { <0.0163354, -0.0105475, -0.00542427>, 0.0032942 pigment { color rgb <0.408, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0205088, -0.011063, -0.00801903>, 0.0032942 pigment { color rgb <0.408, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.000904593, -0.00232105, -0.00681152>, 0.00385454 pigment { color rgb <0.438, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.00427233, -0.001966, -0.00426148>, 0.00385454 pigment { color rgb <0.438, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0046404, -0.00432972, 0.0208289>, 0.00428503 pigment { color rgb <0.950, 0.332, 0.618> } finish { phong 0.3 } }
sphere { <-0.00421032, 0.00139264, 0.0179336>, 0.00428503 pigment { color rgb <0.950, 0.332, 0.618> } finish { phong 0.3 } }
sphere { <-0.00686342, 0.0204483, -0.000411234>, 0.00430269 pigment { color rgb <0.332, 0.798, 0.950> } finish { phong 0.3 } }
sphere { <-0.00120951, 0.0204923, 0.00270097>, 0.00430269 pigment { color rgb <0.332, 0.798, 0.950> } finish { phong 0.3 } }
sphere { <-0.000899877, 0.005238, 0.00882328>, 0.00324089 pigment { color rgb <0.950, 0.922, 0.332> } finish { phong 0.3 } }
sphere { <-0.00133855, 0.010068, 0.00915692>, 0.00324089 pigment { color rgb <0.950, 0.922, 0.332> } finish { phong 0.3 } }
sphere { <0.0222427, -0.0151211, -0.0221502>, 0.00299534 pigment { color rgb <0.742, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0186783, -0.0123904, -0.0219919>, 0.00299534 pigment { color rgb <0.742, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.00490914, 0.00664139, -0.0058561>, 0.00295452 pigment { color rgb <0.332, 0.950, 0.561> } finish { phong 0.3 } }
sphere { <0.000747152, 0.00808837, -0.00633024>, 0.00295452 pigment { color rgb <0.332, 0.950, 0.561> } finish { phong 0.3 } }
sphere { <0.00592785, 0.00674192, -0.0134543>, 0.00412518 pigment { color rgb <0.950, 0.381, 0.332> } finish { phong 0.3 } }
sphere { <0.00233661, 0.00170737, -0.0132426>, 0.00412518 pigment { color rgb <0.950, 0.381, 0.332> } finish { phong 0.3 } }
sphere { <-0.0152563, 0.00951879, 0.00847214>, 0.00352586 pigment { color rgb <0.332, 0.464, 0.950> } finish { phong 0.3 } }
sphere { <-0.0160813, 0.00623383, 0.00441016>, 0.00352586 pigment { color rgb <0.332, 0.464, 0.950> } finish { phong 0.3 } }
sphere { <0.0015036, -0.00617672, -0.0147671>, 0.00329804 pigment { color rgb <0.644, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.00306682, -0.00435915, -0.0152974>, 0.00329804 pigment { color rgb <0.644, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0152021, -0.00822849, 0.0216346>, 0.003268 pigment { color rgb <0.950, 0.332, 0.824> } finish { phong 0.3 } }
sphere { <-0.0119457, -0.00456588, 0.0217409>, 0.003268 pigment { color rgb <0.950, 0.332, 0.824> } finish { phong 0.3 } }
sphere { <-0.016747, 0.00763669, 0.0214925>, 0.00355277 pigment { color rgb <0.332, 0.950, 0.896> } finish { phong 0.3 } }
sphere { <-0.0214612, 0.00525936, 0.0207677>, 0.00355277 pigment { color rgb <0.332, 0.950, 0.896> } finish { phong 0.3 } }
sphere { <0.0154544, -0.00864865, -0.0114533>, 0.00337896 pigment { color rgb <0.950, 0.715, 0.332> } finish { phong 0.3 } }
sphere { <0.0146861, -0.013258, -0.0134162>, 0.00337896 pigment { color rgb <0.950, 0.715, 0.332> } finish { phong 0.3 } }
sphere { <0.00657278, 0.0126077, 0.00811384>, 0.00368309 pigment { color rgb <0.535, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.00565437, 0.00734333, 0.00951536>, 0.00368309 pigment { color rgb <0.535, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.0219857, 0.000976828, 0.0159135>, 0.00303428 pigment { color rgb <0.332, 0.950, 0.355> } finish { phong 0.3 } }
sphere { <-0.0218115, -0.00115777, 0.0118975>, 0.00303428 pigment { color rgb <0.332, 0.950, 0.355> } finish { phong 0.3 } }
sphere { <0.0114766, -0.0114545, 0.000958799>, 0.0029689 pigment { color rgb <0.950, 0.332, 0.490> } finish { phong 0.3 } }
sphere { <0.00894341, -0.00882729, 0.00351081>, 0.0029689 pigment { color rgb <0.950, 0.332, 0.490> } finish { phong 0.3 } }
sphere { <0.0122279, -0.00572138, 0.00692127>, 0.00303108 pigment { color rgb <0.332, 0.670, 0.950> } finish { phong 0.3 } }
sphere { <0.013112, -0.00334726, 0.00314586>, 0.00303108 pigment { color rgb <0.332, 0.670, 0.950> } finish { phong 0.3 } }
sphere { <0.014362, 0.0189687, -0.01987>, 0.00408918 pigment { color rgb <0.851, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.0183013, 0.0173717, -0.0154479>, 0.00408918 pigment { color rgb <0.851, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0101649, -0.00613241, 0.00478573>, 0.0042771 pigment { color rgb <0.869, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.0132449, -0.00309508, 0.0095238>, 0.0042771 pigment { color rgb <0.869, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.00635937, -0.0145772, 0.0215975>, 0.00328104 pigment { color rgb <0.332, 0.950, 0.689> } finish { phong 0.3 } }
sphere { <-0.00967193, -0.0122684, 0.0187836>, 0.00328104 pigment { color rgb <0.332, 0.950, 0.689> } finish { phong 0.3 } }
sphere { <0.00345, -0.0187453, 0.000829894>, 0.00352398 pigment { color rgb <0.950, 0.509, 0.332> } finish { phong 0.3 } }
sphere { <0.000879461, -0.0145322, -0.00106328>, 0.00352398 pigment { color rgb <0.950, 0.509, 0.332> } finish { phong 0.3 } }
sphere { <-0.0150698, 0.0205308, -0.0157829>, 0.00360517 pigment { color rgb <0.332, 0.336, 0.950> } finish { phong 0.3 } }
sphere { <-0.014361, 0.0213882, -0.0210749>, 0.00360517 pigment { color rgb <0.332, 0.336, 0.950> } finish { phong 0.3 } }
sphere { <-0.0115701, -0.0212625, -0.0218883>, 0.00312217 pigment { color rgb <0.517, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0161447, -0.0222656, -0.021895>, 0.00312217 pigment { color rgb <0.517, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.00966083, 0.00447528, 0.00887236>, 0.00422533 pigment { color rgb <0.950, 0.332, 0.697> } finish { phong 0.3 } }
sphere { <-0.00577648, 0.0012743, 0.00502064>, 0.00422533 pigment { color rgb <0.950, 0.332, 0.697> } finish { phong 0.3 } }
sphere { <0.000461304, -0.0209982, -0.0137925>, 0.0041984 pigment { color rgb <0.332, 0.877, 0.950> } finish { phong 0.3 } }
sphere { <-0.00302106, -0.0157621, -0.0134515>, 0.0041984 pigment { color rgb <0.332, 0.877, 0.950> } finish { phong 0.3 } }
sphere { <-0.00585874, 0.00860956, 0.00433809>, 0.00311016 pigment { color rgb <0.950, 0.843, 0.332> } finish { phong 0.3 } }
sphere { <-0.0103538, 0.00982844, 0.00406668>, 0.00311016 pigment { color rgb <0.950, 0.843, 0.332> } finish { phong 0.3 } }
sphere { <-0.0124967, -0.00294318, -0.00125844>, 0.00294592 pigment { color rgb <0.663, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.0153357, -0.00167067, -0.0043965>, 0.00294592 pigment { color rgb <0.663, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0197302, 0.00289834, -0.0113477>, 0.00407374 pigment { color rgb <0.332, 0.950, 0.483> } finish { phong 0.3 } }
sphere { <0.0201836, -0.00306029, -0.0100715>, 0.00407374 pigment { color rgb <0.332, 0.950, 0.483> } finish { phong 0.3 } }
sphere { <0.00793457, -0.0150581, -0.00344879>, 0.00380976 pigment { color rgb <0.950, 0.332, 0.363> } finish { phong 0.3 } }
sphere { <0.00604224, -0.00978016, -0.00234422>, 0.00380976 pigment { color rgb <0.950, 0.332, 0.363> } finish { phong 0.3 } }
sphere { <-0.0149024, -0.00463578, -0.0218218>, 0.00319897 pigment { color rgb <0.332, 0.543, 0.950> } finish { phong 0.3 } }
sphere { <-0.0186992, -0.00172779, -0.0214309>, 0.00319897 pigment { color rgb <0.332, 0.543, 0.950> } finish { phong 0.3 } }
sphere { <0.00331485, -0.0176576, 0.0153691>, 0.00410769 pigment { color rgb <0.723, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.000751132, -0.0132297, 0.0188021>, 0.00410769 pigment { color rgb <0.723, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.00179924, 0.0182242, -0.00827203>, 0.00432116 pigment { color rgb <0.950, 0.332, 0.903> } finish { phong 0.3 } }
sphere { <0.00226832, 0.0149414, -0.00443912>, 0.00432116 pigment { color rgb <0.950, 0.332, 0.903> } finish { phong 0.3 } }
sphere { <-0.0211344, -0.00591764, -0.00927914>, 0.00401976 pigment { color rgb <0.332, 0.950, 0.817> } finish { phong 0.3 } }
sphere { <-0.0210289, -0.00346818, -0.0147878>, 0.00401976 pigment { color rgb <0.332, 0.950, 0.817> } finish { phong 0.3 } }
sphere { <-0.0200702, 0.0206721, -0.00892633>, 0.0042802 pigment { color rgb <0.950, 0.636, 0.332> } finish { phong 0.3 } }
sphere { <-0.0209842, 0.0159166, -0.0131417>, 0.0042802 pigment { color rgb <0.950, 0.636, 0.332> } finish { phong 0.3 } }
sphere { <-0.00403983, -0.0170193, 0.0143226>, 0.00341479 pigment { color rgb <0.456, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.00261106, -0.0219256, 0.0146745>, 0.00341479 pigment { color rgb <0.456, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0158604, -0.0220642, -0.00461923>, 0.00327809 pigment { color rgb <0.389, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.013029, -0.0192555, -0.00174299>, 0.00327809 pigment { color rgb <0.389, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.00929974, 0.00256535, 0.0047135>, 0.00421658 pigment { color rgb <0.950, 0.332, 0.569> } finish { phong 0.3 } }
sphere { <0.0119912, 0.00828773, 0.00459337>, 0.00421658 pigment { color rgb <0.950, 0.332, 0.569> } finish { phong 0.3 } }
sphere { <0.0133689, 0.0121209, -0.0176953>, 0.00316661 pigment { color rgb <0.332, 0.749, 0.950> } finish { phong 0.3 } }
sphere { <0.0147571, 0.00891192, -0.0144802>, 0.00316661 pigment { color rgb <0.332, 0.749, 0.950> } finish { phong 0.3 } }
sphere { <0.00584098, -0.0186907, 0.0219431>, 0.00332621 pigment { color rgb <0.929, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.00928557, -0.0150864, 0.0217505>, 0.00332621 pigment { color rgb <0.929, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.00138688, 0.00486491, 0.0216981>, 0.00330216 pigment { color rgb <0.790, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.00615317, 0.00354114, 0.0214439>, 0.00330216 pigment { color rgb <0.790, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.0127446, -0.0181466, 0.0210402>, 0.00372661 pigment { color rgb <0.332, 0.950, 0.610> } finish { phong 0.3 } }
sphere { <-0.0107053, -0.0186119, 0.0158565>, 0.00372661 pigment { color rgb <0.332, 0.950, 0.610> } finish { phong 0.3 } }
sphere { <-0.0218637, 0.0136917, 0.0160758>, 0.00321518 pigment { color rgb <0.950, 0.430, 0.332> } finish { phong 0.3 } }
sphere { <-0.0173229, 0.0145859, 0.0147192>, 0.00321518 pigment { color rgb <0.950, 0.430, 0.332> } finish { phong 0.3 } }
sphere { <-0.00744174, 0.0109696, 0.0212039>, 0.00382847 pigment { color rgb <0.332, 0.415, 0.950> } finish { phong 0.3 } }
sphere { <-0.0117946, 0.0113826, 0.0174808>, 0.00382847 pigment { color rgb <0.332, 0.415, 0.950> } finish { phong 0.3 } }
sphere { <-0.00907469, 0.00583224, -0.0158896>, 0.00428628 pigment { color rgb <0.595, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.00635512, 0.000970114, -0.0190991>, 0.00428628 pigment { color rgb <0.595, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0164256, -0.0186419, -0.0158726>, 0.00417474 pigment { color rgb <0.950, 0.332, 0.776> } finish { phong 0.3 } }
sphere { <-0.0210996, -0.0152304, -0.0134789>, 0.00417474 pigment { color rgb <0.950, 0.332, 0.776> } finish { phong 0.3 } }
sphere { <-0.0170062, -0.0218832, 0.00487785>, 0.003454 pigment { color rgb <0.332, 0.950, 0.944> } finish { phong 0.3 } }
sphere { <-0.021318, -0.0219442, 0.00774962>, 0.003454 pigment { color rgb <0.332, 0.950, 0.944> } finish { phong 0.3 } }
sphere { <-0.0202945, 0.020589, 0.0177022>, 0.00430455 pigment { color rgb <0.950, 0.764, 0.332> } finish { phong 0.3 } }
sphere { <-0.0205428, 0.0204052, 0.0112528>, 0.00430455 pigment { color rgb <0.950, 0.764, 0.332> } finish { phong 0.3 } }
sphere { <0.00129734, -0.00120847, -0.0208745>, 0.00428903 pigment { color rgb <0.584, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.00222159, 0.00515797, -0.0208053>, 0.00428903 pigment { color rgb <0.584, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.00433693, 0.00408747, -0.00937051>, 0.00420044 pigment { color rgb <0.332, 0.950, 0.404> } finish { phong 0.3 } }
sphere { <-0.00781151, -0.000888999, -0.0110618>, 0.00420044 pigment { color rgb <0.332, 0.950, 0.404> } finish { phong 0.3 } }
sphere { <0.00470388, -0.0179889, 0.00855515>, 0.00315898 pigment { color rgb <0.950, 0.332, 0.441> } finish { phong 0.3 } }
sphere { <0.000944877, -0.020812, 0.00914951>, 0.00315898 pigment { color rgb <0.950, 0.332, 0.441> } finish { phong 0.3 } }
sphere { <0.0209117, 0.00464382, -0.00293474>, 0.00404828 pigment { color rgb <0.332, 0.622, 0.950> } finish { phong 0.3 } }
sphere { <0.0198807, 0.007842, 0.00212323>, 0.00404828 pigment { color rgb <0.332, 0.622, 0.950> } finish { phong 0.3 } }
sphere { <-0.0133923, 0.015904, -0.0098461>, 0.00415968 pigment { color rgb <0.802, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.00987683, 0.0207514, -0.00809216>, 0.00415968 pigment { color rgb <0.802, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.0166775, -0.015139, 0.0214853>, 0.00353025 pigment { color rgb <0.918, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0210294, -0.0127634, 0.0196258>, 0.00353025 pigment { color rgb <0.918, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.00625475, -0.0216037, 0.020885>, 0.00378433 pigment { color rgb <0.332, 0.950, 0.738> } finish { phong 0.3 } }
sphere { <-0.000728638, -0.0204038, 0.0213798>, 0.00378433 pigment { color rgb <0.332, 0.950, 0.738> } finish { phong 0.3 } }
sphere { <-0.0124045, 0.00879714, -0.0218824>, 0.00332756 pigment { color rgb <0.950, 0.558, 0.332> } finish { phong 0.3 } }
sphere { <-0.0133244, 0.0038983, -0.0216204>, 0.00332756 pigment { color rgb <0.950, 0.558, 0.332> } finish { phong 0.3 } }
sphere { <0.0178115, 0.000843234, 0.00273623>, 0.00327703 pigment { color rgb <0.377, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0209195, -0.00262324, 0.00431309>, 0.00327703 pigment { color rgb <0.377, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0154301, 0.00328049, 0.0089229>, 0.00331873 pigment { color rgb <0.468, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.0149665, -0.00150911, 0.0101982>, 0.00331873 pigment { color rgb <0.468, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.00704045, -0.00296475, -0.016757>, 0.00342023 pigment { color rgb <0.950, 0.332, 0.648> } finish { phong 0.3 } }
sphere { <0.0110546, -0.00580474, -0.0152937>, 0.00342023 pigment { color rgb <0.950, 0.332, 0.648> } finish { phong 0.3 } }
sphere { <0.0151799, -0.0121385, 0.0152718>, 0.00362925 pigment { color rgb <0.332, 0.828, 0.950> } finish { phong 0.3 } }
sphere { <0.0163098, -0.0147014, 0.0106038>, 0.00362925 pigment { color rgb <0.332, 0.828, 0.950> } finish { phong 0.3 } }
sphere { <0.0134459, 0.0199197, 0.0191609>, 0.00405749 pigment { color rgb <0.950, 0.892, 0.332> } finish { phong 0.3 } }
sphere { <0.00943556, 0.020775, 0.0146634>, 0.00405749 pigment { color rgb <0.950, 0.892, 0.332> } finish { phong 0.3 } }
sphere { <0.0112352, 4.43239e-05, -0.00236726>, 0.00376095 pigment { color rgb <0.711, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0148322, -0.0039993, -0.00395982>, 0.00376095 pigment { color rgb <0.711, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.0154921, 0.000475445, 0.0206667>, 0.00307946 pigment { color rgb <0.332, 0.950, 0.531> } finish { phong 0.3 } }
sphere { <-0.0141062, -0.00148093, 0.0167184>, 0.00307946 pigment { color rgb <0.332, 0.950, 0.531> } finish { phong 0.3 } }
sphere { <0.0180664, 0.00951889, 0.0105784>, 0.00365801 pigment { color rgb <0.950, 0.351, 0.332> } finish { phong 0.3 } }
sphere { <0.0213432, 0.0134188, 0.00853878>, 0.00365801 pigment { color rgb <0.950, 0.351, 0.332> } finish { phong 0.3 } }
sphere { <0.00975753, -0.0222065, -0.0060443>, 0.0031169 pigment { color rgb <0.332, 0.494, 0.950> } finish { phong 0.3 } }
sphere { <0.012554, -0.0222139, -0.00979111>, 0.0031169 pigment { color rgb <0.332, 0.494, 0.950> } finish { phong 0.3 } }
sphere { <0.00913586, -0.0169709, -0.0209853>, 0.0041682 pigment { color rgb <0.674, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.0119475, -0.0113952, -0.0206738>, 0.0041682 pigment { color rgb <0.674, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0213299, -0.0216368, -0.008634>, 0.00375667 pigment { color rgb <0.950, 0.332, 0.854> } finish { phong 0.3 } }
sphere { <-0.0166429, -0.0185347, -0.008231>, 0.00375667 pigment { color rgb <0.950, 0.332, 0.854> } finish { phong 0.3 } }
sphere { <0.00998786, -0.0172758, 0.012356>, 0.00360923 pigment { color rgb <0.332, 0.950, 0.865> } finish { phong 0.3 } }
sphere { <0.00972914, -0.0125345, 0.00975539>, 0.00360923 pigment { color rgb <0.332, 0.950, 0.865> } finish { phong 0.3 } }
sphere { <-0.0217544, -0.00713924, -0.00230064>, 0.00295667 pigment { color rgb <0.950, 0.685, 0.332> } finish { phong 0.3 } }
sphere { <-0.0200395, -0.0105216, -0.00460021>, 0.00295667 pigment { color rgb <0.950, 0.685, 0.332> } finish { phong 0.3 } }
sphere { <0.00421389, 0.00679342, 0.0161519>, 0.00303229 pigment { color rgb <0.505, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.00868279, 0.00594662, 0.0161404>, 0.00303229 pigment { color rgb <0.505, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0099848, 0.0130703, -0.00136348>, 0.00349842 pigment { color rgb <0.340, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.0061803, 0.00962286, -0.000277841>, 0.00349842 pigment { color rgb <0.340, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.00564038, -0.00511159, 0.00980943>, 0.00428633 pigment { color rgb <0.950, 0.332, 0.520> } finish { phong 0.3 } }
sphere { <0.00189649, -0.00123569, 0.00630242>, 0.00428633 pigment { color rgb <0.950, 0.332, 0.520> } finish { phong 0.3 } }
sphere { <0.0123612, 0.00518665, -0.00845638>, 0.00418211 pigment { color rgb <0.332, 0.701, 0.950> } finish { phong 0.3 } }
sphere { <0.00969206, -0.000273956, -0.0100089>, 0.00418211 pigment { color rgb <0.332, 0.701, 0.950> } finish { phong 0.3 } }
sphere { <-0.0140557, -0.010753, 0.0138387>, 0.00322681 pigment { color rgb <0.881, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.016099, -0.0146845, 0.015787>, 0.00322681 pigment { color rgb <0.881, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0140718, 0.00799523, -0.00604585>, 0.00366336 pigment { color rgb <0.839, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.00980299, 0.00945121, -0.00918473>, 0.00366336 pigment { color rgb <0.839, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.00811647, -0.0147588, -0.00756342>, 0.00372266 pigment { color rgb <0.332, 0.950, 0.659> } finish { phong 0.3 } }
sphere { <-0.0033196, -0.0169169, -0.00568899>, 0.00372266 pigment { color rgb <0.332, 0.950, 0.659> } finish { phong 0.3 } }
sphere { <-0.0220314, -0.0210534, -0.0219749>, 0.00307512 pigment { color rgb <0.950, 0.479, 0.332> } finish { phong 0.3 } }
sphere { <-0.02209, -0.0223015, -0.0175347>, 0.00307512 pigment { color rgb <0.950, 0.479, 0.332> } finish { phong 0.3 } }
sphere { <0.021111, -0.0156955, -0.00268019>, 0.0040108 pigment { color rgb <0.332, 0.366, 0.950> } finish { phong 0.3 } }
sphere { <0.0211644, -0.0207027, 0.000654439>, 0.0040108 pigment { color rgb <0.332, 0.366, 0.950> } finish { phong 0.3 } }
sphere { <-0.0155971, 0.0210084, -0.00176334>, 0.00388554 pigment { color rgb <0.547, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0141825, 0.0153563, -0.00191389>, 0.00388554 pigment { color rgb <0.547, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.0218355, -0.0219545, -0.0064853>, 0.00341776 pigment { color rgb <0.950, 0.332, 0.727> } finish { phong 0.3 } }
sphere { <0.0195168, -0.0219218, -0.0110575>, 0.00341776 pigment { color rgb <0.950, 0.332, 0.727> } finish { phong 0.3 } }
sphere { <0.0079253, -0.0171518, -0.0125302>, 0.00431554 pigment { color rgb <0.332, 0.907, 0.950> } finish { phong 0.3 } }
sphere { <0.00825087, -0.0111181, -0.0102082>, 0.00431554 pigment { color rgb <0.332, 0.907, 0.950> } finish { phong 0.3 } }
sphere { <0.0218285, 0.0050704, -0.0201269>, 0.00323442 pigment { color rgb <0.950, 0.813, 0.332> } finish { phong 0.3 } }
sphere { <0.020673, 0.000748618, -0.0182494>, 0.00323442 pigment { color rgb <0.950, 0.813, 0.332> } finish { phong 0.3 } }
sphere { <-0.0184393, 0.0148362, 0.0218322>, 0.00310377 pigment { color rgb <0.633, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.0219096, 0.0117353, 0.0219618>, 0.00310377 pigment { color rgb <0.633, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.00417058, -0.0221514, -0.00803527>, 0.00322743 pigment { color rgb <0.332, 0.950, 0.452> } finish { phong 0.3 } }
sphere { <0.000980424, -0.0221049, -0.00439419>, 0.00322743 pigment { color rgb <0.332, 0.950, 0.452> } finish { phong 0.3 } }
sphere { <-0.0143811, 0.0147717, -0.0213751>, 0.00353203 pigment { color rgb <0.950, 0.332, 0.393> } finish { phong 0.3 } }
sphere { <-0.00938185, 0.0165135, -0.0215829>, 0.00353203 pigment { color rgb <0.950, 0.332, 0.393> } finish { phong 0.3 } }
sphere { <-0.00155636, 0.00726675, 0.0147345>, 0.0030587 pigment { color rgb <0.332, 0.573, 0.950> } finish { phong 0.3 } }
sphere { <-0.00610475, 0.00776733, 0.0143999>, 0.0030587 pigment { color rgb <0.332, 0.573, 0.950> } finish { phong 0.3 } }
sphere { <0.00227516, 0.000396966, 0.0139409>, 0.0034662 pigment { color rgb <0.753, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.000731143, -0.0043075, 0.0155274>, 0.0034662 pigment { color rgb <0.753, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0206248, -0.0193135, 0.020075>, 0.00432381 pigment { color rgb <0.950, 0.332, 0.933> } finish { phong 0.3 } }
sphere { <-0.0208404, -0.0128774, 0.020846>, 0.00432381 pigment { color rgb <0.950, 0.332, 0.933> } finish { phong 0.3 } }
sphere { <0.00792377, -0.00311519, 0.01728>, 0.004052 pigment { color rgb <0.332, 0.950, 0.787> } finish { phong 0.3 } }
sphere { <0.00834037, -0.00911342, 0.0163913>, 0.004052 pigment { color rgb <0.332, 0.950, 0.787> } finish { phong 0.3 } }
sphere { <-0.0207667, -0.00682, 0.0077363>, 0.00435657 pigment { color rgb <0.950, 0.606, 0.332> } finish { phong 0.3 } }
sphere { <-0.0190765, -0.0026373, 0.00300841>, 0.00435657 pigment { color rgb <0.950, 0.606, 0.332> } finish { phong 0.3 } }
sphere { <0.0122375, 0.0134711, -0.00861709>, 0.00410916 pigment { color rgb <0.426, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.00858731, 0.0184154, -0.0090875>, 0.00410916 pigment { color rgb <0.426, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0038173, -0.0117071, 0.00608604>, 0.00364419 pigment { color rgb <0.419, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.000317128, -0.0152526, 0.00562066>, 0.00364419 pigment { color rgb <0.419, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.00162532, 0.0211341, 0.0146705>, 0.0037988 pigment { color rgb <0.950, 0.332, 0.599> } finish { phong 0.3 } }
sphere { <-0.0048626, 0.0208366, 0.00999065>, 0.0037988 pigment { color rgb <0.950, 0.332, 0.599> } finish { phong 0.3 } }
sphere { <0.0206184, -0.0105924, -0.0158205>, 0.00365351 pigment { color rgb <0.332, 0.779, 0.950> } finish { phong 0.3 } }
sphere { <0.0213743, -0.0156386, -0.0138211>, 0.00365351 pigment { color rgb <0.332, 0.779, 0.950> } finish { phong 0.3 } }
sphere { <-0.00176093, -0.00237522, -3.18369e-05>, 0.00323823 pigment { color rgb <0.950, 0.940, 0.332> } finish { phong 0.3 } }
sphere { <0.00150727, -0.00588283, 0.000748734>, 0.00323823 pigment { color rgb <0.950, 0.940, 0.332> } finish { phong 0.3 } }
sphere { <0.0210645, 0.0120001, -0.00602692>, 0.00393611 pigment { color rgb <0.760, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0210646, 0.0107786, -0.0118034>, 0.00393611 pigment { color rgb <0.760, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0213563, -0.00560876, -0.0212346>, 0.00383727 pigment { color rgb <0.332, 0.950, 0.580> } finish { phong 0.3 } }
sphere { <0.0158293, -0.00447079, -0.0201>, 0.00383727 pigment { color rgb <0.332, 0.950, 0.580> } finish { phong 0.3 } }
sphere { <-0.0111741, -0.022072, -0.0099444>, 0.00329345 pigment { color rgb <0.950, 0.400, 0.332> } finish { phong 0.3 } }
sphere { <-0.00630432, -0.0212576, -0.00977946>, 0.00329345 pigment { color rgb <0.950, 0.400, 0.332> } finish { phong 0.3 } }
sphere { <0.0111455, -0.0207457, 0.0181564>, 0.00384673 pigment { color rgb <0.332, 0.445, 0.950> } finish { phong 0.3 } }
sphere { <0.015973, -0.0206344, 0.0149978>, 0.00384673 pigment { color rgb <0.332, 0.445, 0.950> } finish { phong 0.3 } }
sphere { <0.00338876, 0.0204014, 0.0208005>, 0.00406778 pigment { color rgb <0.626, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <4.65155e-05, 0.0152982, 0.020933>, 0.00406778 pigment { color rgb <0.626, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0215056, -0.0165608, -0.00346034>, 0.00355835 pigment { color rgb <0.950, 0.332, 0.806> } finish { phong 0.3 } }
sphere { <-0.0169245, -0.0181768, -0.00124879>, 0.00355835 pigment { color rgb <0.950, 0.332, 0.806> } finish { phong 0.3 } }
sphere { <0.00180937, 0.00358265, -0.00101519>, 0.00303145 pigment { color rgb <0.332, 0.950, 0.914> } finish { phong 0.3 } }
sphere { <-0.000804425, 0.0056594, 0.00207219>, 0.00303145 pigment { color rgb <0.332, 0.950, 0.914> } finish { phong 0.3 } }
sphere { <0.00836174, 0.0185407, 0.00393245>, 0.00379548 pigment { color rgb <0.950, 0.734, 0.332> } finish { phong 0.3 } }
sphere { <0.00809747, 0.0203813, -0.00144854>, 0.00379548 pigment { color rgb <0.950, 0.734, 0.332> } finish { phong 0.3 } }
sphere { <-0.00411229, 0.0108713, -0.0207293>, 0.00425909 pigment { color rgb <0.554, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.0016673, 0.00995505, -0.0148986>, 0.00425909 pigment { color rgb <0.554, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.0124498, 0.0203512, 0.00486628>, 0.00337469 pigment { color rgb <0.332, 0.950, 0.374> } finish { phong 0.3 } }
sphere { <-0.0137129, 0.0154734, 0.00535153>, 0.00337469 pigment { color rgb <0.332, 0.950, 0.374> } finish { phong 0.3 } }
sphere { <-0.00643434, 0.0201172, -0.015561>, 0.00424915 pigment { color rgb <0.950, 0.332, 0.472> } finish { phong 0.3 } }
sphere { <-0.000120049, 0.0204584, -0.0163595>, 0.00424915 pigment { color rgb <0.950, 0.332, 0.472> } finish { phong 0.3 } }
sphere { <0.00552763, -0.0117987, -0.0171819>, 0.00336735 pigment { color rgb <0.332, 0.652, 0.950> } finish { phong 0.3 } }
sphere { <0.00483995, -0.00933014, -0.0215346>, 0.00336735 pigment { color rgb <0.332, 0.652, 0.950> } finish { phong 0.3 } }
sphere { <-0.00434046, -0.00990981, -0.002705>, 0.00368031 pigment { color rgb <0.832, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.00980525, -0.0100612, -0.00193774>, 0.00368031 pigment { color rgb <0.832, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.000869593, -0.0113385, -0.00757493>, 0.00369915 pigment { color rgb <0.888, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.00328547, -0.0086847, -0.0101207>, 0.00369915 pigment { color rgb <0.888, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.01542, 0.0169689, 0.00571296>, 0.0036505 pigment { color rgb <0.332, 0.950, 0.708> } finish { phong 0.3 } }
sphere { <0.0144564, 0.0158577, 0.0109875>, 0.0036505 pigment { color rgb <0.332, 0.950, 0.708> } finish { phong 0.3 } }
sphere { <0.00883649, -0.0164014, 0.00353638>, 0.00324677 pigment { color rgb <0.950, 0.527, 0.332> } finish { phong 0.3 } }
sphere { <0.0112868, -0.0193524, 0.0065374>, 0.00324677 pigment { color rgb <0.950, 0.527, 0.332> } finish { phong 0.3 } }
sphere { <-0.021032, 0.0175563, 0.0023374>, 0.00401989 pigment { color rgb <0.347, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.0211495, 0.0122906, 0.0052729>, 0.00401989 pigment { color rgb <0.347, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.00907762, 0.012999, 0.015702>, 0.00405469 pigment { color rgb <0.498, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.00695481, 0.011036, 0.0210528>, 0.00405469 pigment { color rgb <0.498, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.00235571, -0.00177639, 0.0217614>, 0.00324209 pigment { color rgb <0.950, 0.332, 0.678> } finish { phong 0.3 } }
sphere { <0.00266978, -0.00662929, 0.0217321>, 0.00324209 pigment { color rgb <0.950, 0.332, 0.678> } finish { phong 0.3 } }
sphere { <0.0128174, 0.00267272, -0.0163779>, 0.0036405 pigment { color rgb <0.332, 0.858, 0.950> } finish { phong 0.3 } }
sphere { <0.0100238, 0.00547672, -0.02014>, 0.0036405 pigment { color rgb <0.332, 0.858, 0.950> } finish { phong 0.3 } }
sphere { <-0.0212526, -0.0145592, 0.0110282>, 0.00356468 pigment { color rgb <0.950, 0.862, 0.332> } finish { phong 0.3 } }
sphere { <-0.0168416, -0.0174201, 0.0100539>, 0.00356468 pigment { color rgb <0.950, 0.862, 0.332> } finish { phong 0.3 } }
sphere { <0.0220185, -0.00228629, -0.00260208>, 0.00298253 pigment { color rgb <0.681, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0220182, -0.00656208, -0.00391832>, 0.00298253 pigment { color rgb <0.681, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0148323, -0.0200991, -0.0163337>, 0.00423007 pigment { color rgb <0.332, 0.950, 0.501> } finish { phong 0.3 } }
sphere { <0.0203331, -0.0211166, -0.019328>, 0.00423007 pigment { color rgb <0.332, 0.950, 0.501> } finish { phong 0.3 } }
sphere { <-0.00409263, -0.00984628, -0.0199878>, 0.00434173 pigment { color rgb <0.950, 0.332, 0.344> } finish { phong 0.3 } }
sphere { <-0.00669555, -0.0157561, -0.0208322>, 0.00434173 pigment { color rgb <0.950, 0.332, 0.344> } finish { phong 0.3 } }
sphere { <0.0211017, -0.00487205, 0.0112267>, 0.003984 pigment { color rgb <0.332, 0.524, 0.950> } finish { phong 0.3 } }
sphere { <0.0211234, 0.000916237, 0.0127125>, 0.003984 pigment { color rgb <0.332, 0.524, 0.950> } finish { phong 0.3 } }
sphere { <-0.0061433, -0.0220029, 0.00896979>, 0.00324789 pigment { color rgb <0.704, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.00997987, -0.0220014, 0.0059672>, 0.00324789 pigment { color rgb <0.704, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.0174669, -0.0165013, -0.0085656>, 0.00297682 pigment { color rgb <0.950, 0.332, 0.885> } finish { phong 0.3 } }
sphere { <0.0131499, -0.0160238, -0.00752926>, 0.00297682 pigment { color rgb <0.950, 0.332, 0.885> } finish { phong 0.3 } }
sphere { <0.0133386, 0.00234412, 0.0148728>, 0.00307511 pigment { color rgb <0.332, 0.950, 0.835> } finish { phong 0.3 } }
sphere { <0.00989634, 0.00187987, 0.0118376>, 0.00307511 pigment { color rgb <0.332, 0.950, 0.835> } finish { phong 0.3 } }
sphere { <-0.00266729, -0.00907612, 0.00431617>, 0.00331334 pigment { color rgb <0.950, 0.655, 0.332> } finish { phong 0.3 } }
sphere { <-0.00622201, -0.0125489, 0.00424605>, 0.00331334 pigment { color rgb <0.950, 0.655, 0.332> } finish { phong 0.3 } }
sphere { <0.0216306, 0.0113147, -0.0189634>, 0.00312294 pigment { color rgb <0.475, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0194307, 0.0142491, -0.0218777>, 0.00312294 pigment { color rgb <0.475, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.019363, 0.0149693, 0.0205831>, 0.00369972 pigment { color rgb <0.370, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.0162289, 0.0117239, 0.0173515>, 0.00369972 pigment { color rgb <0.370, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.0168195, -0.0220006, 0.0217379>, 0.00343013 pigment { color rgb <0.950, 0.332, 0.550> } finish { phong 0.3 } }
sphere { <0.0217542, -0.0216546, 0.0203233>, 0.00343013 pigment { color rgb <0.950, 0.332, 0.550> } finish { phong 0.3 } }
sphere { <0.0129848, 0.000722777, 0.021382>, 0.00375673 pigment { color rgb <0.332, 0.731, 0.950> } finish { phong 0.3 } }
sphere { <0.0129979, 0.00635742, 0.0213114>, 0.00375673 pigment { color rgb <0.332, 0.731, 0.950> } finish { phong 0.3 } }
sphere { <-0.0206982, -0.00835619, -0.0212699>, 0.00390586 pigment { color rgb <0.911, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0212513, -0.0141882, -0.0211848>, 0.00390586 pigment { color rgb <0.911, 0.950, 0.332> } finish { phong 0.3 } }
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
