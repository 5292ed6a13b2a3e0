// Written by shearbox (report/povray_snapshot.cpp): the packing, spheres coloured by body.
#version 3.7;
global_settings { assumed_gamma 1.0 }
background { color rgb <1, 1, 1> }
camera { location <0.071034, 0.0662421, -0.109287> look_at <0, 0.00613643, -3.61436e-06> right x*640/480 angle 40 }
light_source { <0.12481, 0.380566, -0.187219> color rgb <1, 1, 1> }
light_source { <0.071034, 0.0662421, -0.109287> color rgb <0.4, 0.4, 0.4> shadowless }
sphere { <-0.00202108, -0.0113126, 0.0101954>, 0.0042154 pigment { color rgb <0.950, 0.332, 0.332> } finish { phong 0.3 } }
sphere { <-0.00597172, -0.0135263, 0.0146083>, 0.0042154 pigment { color rgb <0.950, 0.332, 0.332> } finish { phong 0.3 } }
sphere { <-0.00616571, 0.00665454, 0.0134284>, 0.00355489 pigment { color rgb <0.332, 0.513, 0.950> } finish { phong 0.3 } }
sphere { <-0.0104754, 0.00773293, 0.0163775>, 0.00355489 pigment { color rgb <0.332, 0.513, 0.950> } finish { phong 0.3 } }
sphere { <-0.0219261, -0.0222966, -0.00147826>, 0.00296265 pigment { color rgb <0.693, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0220723, -0.0180615, -0.000139691>, 0.00296265 pigment { color rgb <0.693, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.020698, 0.00312525, 0.0143796>, 0.00434343 pigment { color rgb <0.950, 0.332, 0.873> } finish { phong 0.3 } }
sphere { <0.0169605, -0.00220943, 0.0145189>, 0.00434343 pigment { color rgb <0.950, 0.332, 0.873> } finish { phong 0.3 } }
sphere { <0.0146559, 0.00568416, -0.0219232>, 0.00307948 pigment { color rgb <0.332, 0.950, 0.847> } finish { phong 0.3 } }
sphere { <0.0160315, 0.00358788, -0.0180437>, 0.00307948 pigment { color rgb <0.332, 0.950, 0.847> } finish { phong 0.3 } }
sphere { <-0.0076437, -0.021864, -0.0181078>, 0.00340255 pigment { color rgb <0.950, 0.667, 0.332> } finish { phong 0.3 } }
sphere { <-0.0095223, -0.0177452, -0.0157508>, 0.00340255 pigment { color rgb <0.950, 0.667, 0.332> } finish { phong 0.3 } }
sphere { <-0.0154103, 0.00266476, -0.0100648>, 0.00317819 pigment { color rgb <0.486, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.0149869, 0.00577171, -0.00647391>, 0.00317819 pigment { color rgb <0.486, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.0024325, 0.0132387, 0.0136654>, 0.004052 pigment { color rgb <0.359, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.00364184, 0.0113064, 0.00803101>, 0.004052 pigment { color rgb <0.359, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.0157728, -0.0178212, 0.00435947>, 0.0032832 pigment { color rgb <0.950, 0.332, 0.539> } finish { phong 0.3 } }
sphere { <0.0190035, -0.0214898, 0.00495748>, 0.0032832 pigment { color rgb <0.950, 0.332, 0.539> } finish { phong 0.3 } }
sphere { <-0.00936837, 0.0134459, 0.00145038>, 0.00431587 pigment { color rgb <0.332, 0.719, 0.950> } finish { phong 0.3 } }
sphere { <-0.00999888, 0.0187024, 0.00517609>, 0.00431587 pigment { color rgb <0.332, 0.719, 0.950> } finish { phong 0.3 } }
sphere { <0.00248088, 0.0145846, 0.00518382>, 0.00350364 pigment { color rgb <0.899, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.00415201, 0.0133892, 0.010021>, 0.00350364 pigment { color rgb <0.899, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.020757, -0.00894352, 0.0202409>, 0.00403663 pigment { color rgb <0.820, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.0209721, -0.00862947, 0.014198>, 0.00403663 pigment { color rgb <0.820, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0122739, 0.0205947, -0.00328744>, 0.00369002 pigment { color rgb <0.332, 0.950, 0.640> } finish { phong 0.3 } }
sphere { <0.0124353, 0.0153562, -0.00506764>, 0.00369002 pigment { color rgb <0.332, 0.950, 0.640> } finish { phong 0.3 } }
sphere { <-0.0138169, -0.00178737, 0.011092>, 0.00373565 pigment { color rgb <0.950, 0.460, 0.332> } finish { phong 0.3 } }
sphere { <-0.0101607, 0.000728643, 0.0145126>, 0.00373565 pigment { color rgb <0.950, 0.460, 0.332> } finish { phong 0.3 } }
sphere { <0.00763162, 0.0144909, -0.0210671>, 0.00395942 pigment { color rgb <0.332, 0.385, 0.950> } finish { phong 0.3 } }
sphere { <0.00630537, 0.0202079, -0.0201558>, 0.00395942 pigment { color rgb <0.332, 0.385, 0.950> } finish { phong 0.3 } }
sphere { <-0.0214375, 0.00425708, -0.0070402>, 0.00368202 pigment { color rgb <0.565, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0213934, 0.00977436, -0.00728847>, 0.00368202 pigment { color rgb <0.565, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0214128, 0.000598091, 0.0022074>, 0.00363879 pigment { color rgb <0.950, 0.332, 0.745> } finish { phong 0.3 } }
sphere { <-0.0206082, -0.00152223, -0.00275734>, 0.00363879 pigment { color rgb <0.950, 0.332, 0.745> } finish { phong 0.3 } }
sphere { <-0.0130113, -0.0037594, -0.0151133>, 0.00404225 pigment { color rgb <0.332, 0.926, 0.950> } finish { phong 0.3 } }
sphere { <-0.0086653, -0.00789254, -0.014222>, 0.00404225 pigment { color rgb <0.332, 0.926, 0.950> } finish { phong 0.3 } }
sphere { <-0.0105666, 0.00154125, -0.00575144>, 0.00322326 pigment { color rgb <0.950, 0.794, 0.332> } finish { phong 0.3 } }
sphere { <-0.00940494, -0.00219863, -0.00858693>, 0.00322326 pigment { color rgb <0.950, 0.794, 0.332> } finish { phong 0.3 } }
sphere { <0.0190993, -0.00609853, 0.000232598>, 0.00415815 pigment { color rgb <0.614, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0187743, -0.000156815, -0.00163646>, 0.00415815 pigment { color rgb <0.614, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.0107285, 0.00938169, -0.0208383>, 0.00417473 pigment { color rgb <0.332, 0.950, 0.434> } finish { phong 0.3 } }
sphere { <-0.0120358, 0.00438577, -0.0172963>, 0.00417473 pigment { color rgb <0.332, 0.950, 0.434> } finish { phong 0.3 } }
sphere { <0.00367647, -0.0206945, -0.0211308>, 0.00388923 pigment { color rgb <0.950, 0.332, 0.411> } finish { phong 0.3 } }
sphere { <0.00103374, -0.0154941, -0.0212004>, 0.00388923 pigment { color rgb <0.950, 0.332, 0.411> } finish { phong 0.3 } }
sphere { <-0.0186513, 0.0117333, 0.0133026>, 0.00428298 pigment { color rgb <0.332, 0.592, 0.950> } finish { phong 0.3 } }
sphere { <-0.0158509, 0.012736, 0.018997>, 0.00428298 pigment { color rgb <0.332, 0.592, 0.950> } finish { phong 0.3 } }
sphere { <-0.00843346, -0.00236361, -0.0212089>, 0.00340536 pigment { color rgb <0.772, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0108214, -0.00686323, -0.0215873>, 0.00340536 pigment { color rgb <0.772, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0133316, -0.0039324, -0.00213344>, 0.00418888 pigment { color rgb <0.948, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.0112532, -0.00881769, 0.00122727>, 0.00418888 pigment { color rgb <0.948, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0129851, -0.00387322, 0.0212868>, 0.00376562 pigment { color rgb <0.332, 0.950, 0.768> } finish { phong 0.3 } }
sphere { <0.0136989, 0.00172907, 0.0211896>, 0.00376562 pigment { color rgb <0.332, 0.950, 0.768> } finish { phong 0.3 } }
sphere { <-0.00791139, -0.017094, -0.00701421>, 0.00352776 pigment { color rgb <0.950, 0.588, 0.332> } finish { phong 0.3 } }
sphere { <-0.00963934, -0.0153053, -0.00234341>, 0.00352776 pigment { color rgb <0.950, 0.588, 0.332> } finish { phong 0.3 } }
sphere { <0.0171773, -0.00274824, -0.00841753>, 0.0032942 pigment { color rgb <0.408, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0212419, -0.00544182, -0.00761749>, 0.0032942 pigment { color rgb <0.408, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.00261878, -0.00267529, -0.0019702>, 0.00385454 pigment { color rgb <0.438, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.00220097, 0.00232104, -0.00484969>, 0.00385454 pigment { color rgb <0.438, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.00121658, -0.00283285, 0.0207161>, 0.00428503 pigment { color rgb <0.950, 0.332, 0.618> } finish { phong 0.3 } }
sphere { <-0.00227453, -0.000710794, 0.0147419>, 0.00428503 pigment { color rgb <0.950, 0.332, 0.618> } finish { phong 0.3 } }
sphere { <-0.0167326, 0.0140024, -0.0028418>, 0.00430269 pigment { color rgb <0.332, 0.798, 0.950> } finish { phong 0.3 } }
sphere { <-0.0152324, 0.0201081, -0.0013846>, 0.00430269 pigment { color rgb <0.332, 0.798, 0.950> } finish { phong 0.3 } }
sphere { <0.000787035, -0.000224784, 0.00443616>, 0.00324089 pigment { color rgb <0.950, 0.922, 0.332> } finish { phong 0.3 } }
sphere { <-0.00160892, 0.00323279, 0.00199951>, 0.00324089 pigment { color rgb <0.950, 0.922, 0.332> } finish { phong 0.3 } }
sphere { <0.0220639, -0.0126724, -0.0220169>, 0.00299534 pigment { color rgb <0.742, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0207913, -0.00840271, -0.0214361>, 0.00299534 pigment { color rgb <0.742, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.00260053, 0.01691, -0.00755226>, 0.00295452 pigment { color rgb <0.332, 0.950, 0.561> } finish { phong 0.3 } }
sphere { <0.00535814, 0.0195748, -0.00533076>, 0.00295452 pigment { color rgb <0.332, 0.950, 0.561> } finish { phong 0.3 } }
sphere { <0.006985, 0.00322984, -0.0127567>, 0.00412518 pigment { color rgb <0.950, 0.381, 0.332> } finish { phong 0.3 } }
sphere { <0.00274198, 0.00756485, -0.0115348>, 0.00412518 pigment { color rgb <0.950, 0.381, 0.332> } finish { phong 0.3 } }
sphere { <-0.0124526, 0.00584987, 0.00625758>, 0.00352586 pigment { color rgb <0.332, 0.464, 0.950> } finish { phong 0.3 } }
sphere { <-0.0146579, 0.00139027, 0.00446316>, 0.00352586 pigment { color rgb <0.332, 0.464, 0.950> } finish { phong 0.3 } }
sphere { <0.00234677, -0.00571963, -0.0155863>, 0.00329804 pigment { color rgb <0.644, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.00128411, -0.00238032, -0.0159594>, 0.00329804 pigment { color rgb <0.644, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0131503, -0.00672194, 0.0207677>, 0.003268 pigment { color rgb <0.950, 0.332, 0.824> } finish { phong 0.3 } }
sphere { <-0.0105333, -0.0026943, 0.021747>, 0.003268 pigment { color rgb <0.950, 0.332, 0.824> } finish { phong 0.3 } }
sphere { <-0.0176713, -0.00195132, 0.0216336>, 0.00355277 pigment { color rgb <0.332, 0.950, 0.896> } finish { phong 0.3 } }
sphere { <-0.0214234, 0.00183076, 0.0215015>, 0.00355277 pigment { color rgb <0.332, 0.950, 0.896> } finish { phong 0.3 } }
sphere { <0.0149412, -0.00503356, -0.0142595>, 0.00337896 pigment { color rgb <0.950, 0.715, 0.332> } finish { phong 0.3 } }
sphere { <0.0151327, -0.0100862, -0.013909>, 0.00337896 pigment { color rgb <0.950, 0.715, 0.332> } finish { phong 0.3 } }
sphere { <0.00376465, 0.00911482, 0.000945295>, 0.00368309 pigment { color rgb <0.535, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.00345114, 0.00706441, 0.00606576>, 0.00368309 pigment { color rgb <0.535, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.0177354, 0.000611794, 0.0159053>, 0.00303428 pigment { color rgb <0.332, 0.950, 0.355> } finish { phong 0.3 } }
sphere { <-0.021386, -0.00207728, 0.0163015>, 0.00303428 pigment { color rgb <0.332, 0.950, 0.355> } finish { phong 0.3 } }
sphere { <0.0150502, -0.0126958, 0.00105817>, 0.0029689 pigment { color rgb <0.950, 0.332, 0.490> } finish { phong 0.3 } }
sphere { <0.0116452, -0.013164, 0.00389001>, 0.0029689 pigment { color rgb <0.950, 0.332, 0.490> } finish { phong 0.3 } }
sphere { <0.00988348, 0.00770039, 0.00346801>, 0.00303108 pigment { color rgb <0.332, 0.670, 0.950> } finish { phong 0.3 } }
sphere { <0.0105498, 0.0114854, 0.00103872>, 0.00303108 pigment { color rgb <0.332, 0.670, 0.950> } finish { phong 0.3 } }
sphere { <0.00981203, 0.0191111, -0.0129467>, 0.00408918 pigment { color rgb <0.851, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.0153209, 0.0165169, -0.0122078>, 0.00408918 pigment { color rgb <0.851, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.00917882, -0.0143922, 0.00692582>, 0.0042771 pigment { color rgb <0.869, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.0106781, -0.00872398, 0.00953046>, 0.0042771 pigment { color rgb <0.869, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.00246543, -0.0108529, 0.0214261>, 0.00328104 pigment { color rgb <0.332, 0.950, 0.689> } finish { phong 0.3 } }
sphere { <-0.00642716, -0.0082716, 0.020061>, 0.00328104 pigment { color rgb <0.332, 0.950, 0.689> } finish { phong 0.3 } }
sphere { <0.00556024, -0.0218513, -0.00384975>, 0.00352398 pigment { color rgb <0.950, 0.509, 0.332> } finish { phong 0.3 } }
sphere { <0.0013973, -0.02179, -0.000592814>, 0.00352398 pigment { color rgb <0.950, 0.509, 0.332> } finish { phong 0.3 } }
sphere { <-0.0214985, 0.0208106, -0.021159>, 0.00360517 pigment { color rgb <0.332, 0.336, 0.950> } finish { phong 0.3 } }
sphere { <-0.0214866, 0.0154049, -0.0213075>, 0.00360517 pigment { color rgb <0.332, 0.336, 0.950> } finish { phong 0.3 } }
sphere { <-0.0141591, -0.0221978, -0.0216886>, 0.00312217 pigment { color rgb <0.517, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0149126, -0.020993, -0.0172262>, 0.00312217 pigment { color rgb <0.517, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.00739339, 5.39255e-05, 0.0067575>, 0.00422533 pigment { color rgb <0.950, 0.332, 0.697> } finish { phong 0.3 } }
sphere { <-0.00434296, -0.00529078, 0.00524116>, 0.00422533 pigment { color rgb <0.950, 0.332, 0.697> } finish { phong 0.3 } }
sphere { <-0.00118821, -0.0183106, -0.0141337>, 0.0041984 pigment { color rgb <0.332, 0.877, 0.950> } finish { phong 0.3 } }
sphere { <-0.00137303, -0.0120157, -0.0141185>, 0.0041984 pigment { color rgb <0.332, 0.877, 0.950> } finish { phong 0.3 } }
sphere { <-0.00831523, 0.00261929, 2.18793e-05>, 0.00311016 pigment { color rgb <0.950, 0.843, 0.332> } finish { phong 0.3 } }
sphere { <-0.00665137, 0.00674083, 0.00143925>, 0.00311016 pigment { color rgb <0.950, 0.843, 0.332> } finish { phong 0.3 } }
sphere { <-0.0135979, 0.0112757, -0.00860624>, 0.00294592 pigment { color rgb <0.663, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.0120356, 0.00852678, -0.0116932>, 0.00294592 pigment { color rgb <0.663, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0209234, 0.0104536, -0.0090252>, 0.00407374 pigment { color rgb <0.332, 0.950, 0.483> } finish { phong 0.3 } }
sphere { <0.0209134, 0.00670223, -0.0138488>, 0.00407374 pigment { color rgb <0.332, 0.950, 0.483> } finish { phong 0.3 } }
sphere { <0.0114491, -0.0142537, -0.00416253>, 0.00380976 pigment { color rgb <0.950, 0.332, 0.363> } finish { phong 0.3 } }
sphere { <0.0108308, -0.00882323, -0.00249391>, 0.00380976 pigment { color rgb <0.950, 0.332, 0.363> } finish { phong 0.3 } }
sphere { <-0.0148177, -0.00199377, -0.0218484>, 0.00319897 pigment { color rgb <0.332, 0.543, 0.950> } finish { phong 0.3 } }
sphere { <-0.0171067, 0.00222216, -0.0219569>, 0.00319897 pigment { color rgb <0.332, 0.543, 0.950> } finish { phong 0.3 } }
sphere { <0.00702999, -0.0149329, 0.0146774>, 0.00410769 pigment { color rgb <0.723, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.00443132, -0.0111553, 0.0187933>, 0.00410769 pigment { color rgb <0.723, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.00884504, 0.0171728, -0.00623865>, 0.00432116 pigment { color rgb <0.950, 0.332, 0.903> } finish { phong 0.3 } }
sphere { <-0.00470197, 0.0199749, -0.00211602>, 0.00432116 pigment { color rgb <0.950, 0.332, 0.903> } finish { phong 0.3 } }
sphere { <-0.0210807, -0.00875641, -0.00781336>, 0.00401976 pigment { color rgb <0.332, 0.950, 0.817> } finish { phong 0.3 } }
sphere { <-0.0191655, -0.00343867, -0.0099134>, 0.00401976 pigment { color rgb <0.332, 0.950, 0.817> } finish { phong 0.3 } }
sphere { <-0.0207816, 0.00804854, -0.0208102>, 0.0042802 pigment { color rgb <0.950, 0.636, 0.332> } finish { phong 0.3 } }
sphere { <-0.0197191, 0.00762639, -0.0144925>, 0.0042802 pigment { color rgb <0.950, 0.636, 0.332> } finish { phong 0.3 } }
sphere { <0.000184523, -0.0169007, 0.016651>, 0.00341479 pigment { color rgb <0.456, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.000419447, -0.0212918, 0.0140243>, 0.00341479 pigment { color rgb <0.456, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0162235, -0.0219722, -0.00453122>, 0.00327809 pigment { color rgb <0.389, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.0130562, -0.0219729, -0.000770054>, 0.00327809 pigment { color rgb <0.389, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.0208415, 0.0181674, 0.0155878>, 0.00421658 pigment { color rgb <0.950, 0.332, 0.569> } finish { phong 0.3 } }
sphere { <0.0207882, 0.0146374, 0.0208357>, 0.00421658 pigment { color rgb <0.950, 0.332, 0.569> } finish { phong 0.3 } }
sphere { <0.018861, 0.0175959, -0.0210726>, 0.00316661 pigment { color rgb <0.332, 0.749, 0.950> } finish { phong 0.3 } }
sphere { <0.014658, 0.0155049, -0.0217974>, 0.00316661 pigment { color rgb <0.332, 0.749, 0.950> } finish { phong 0.3 } }
sphere { <0.00936271, -0.0157252, 0.021741>, 0.00332621 pigment { color rgb <0.929, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.0116527, -0.0112933, 0.0216539>, 0.00332621 pigment { color rgb <0.929, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.00384601, 0.0049034, 0.0216555>, 0.00330216 pigment { color rgb <0.790, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.00854683, 0.006462, 0.0217429>, 0.00330216 pigment { color rgb <0.790, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.00953264, -0.0215568, 0.0210347>, 0.00372661 pigment { color rgb <0.332, 0.950, 0.610> } finish { phong 0.3 } }
sphere { <-0.00699153, -0.0211359, 0.0160736>, 0.00372661 pigment { color rgb <0.332, 0.950, 0.610> } finish { phong 0.3 } }
sphere { <-0.0217989, 0.00836478, 0.0200194>, 0.00321518 pigment { color rgb <0.950, 0.430, 0.332> } finish { phong 0.3 } }
sphere { <-0.0218071, 0.00564059, 0.0160397>, 0.00321518 pigment { color rgb <0.950, 0.430, 0.332> } finish { phong 0.3 } }
sphere { <-0.00279322, 0.00741372, 0.0210046>, 0.00382847 pigment { color rgb <0.332, 0.415, 0.950> } finish { phong 0.3 } }
sphere { <-0.00681202, 0.00331403, 0.0211478>, 0.00382847 pigment { color rgb <0.332, 0.415, 0.950> } finish { phong 0.3 } }
sphere { <-0.00503989, 0.00873055, -0.0144062>, 0.00428628 pigment { color rgb <0.595, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0053757, 0.00257841, -0.0125689>, 0.00428628 pigment { color rgb <0.595, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0178485, -0.0149645, -0.01977>, 0.00417474 pigment { color rgb <0.950, 0.332, 0.776> } finish { phong 0.3 } }
sphere { <-0.020427, -0.011329, -0.0153713>, 0.00417474 pigment { color rgb <0.950, 0.332, 0.776> } finish { phong 0.3 } }
sphere { <-0.0169527, -0.0215083, 0.00239573>, 0.003454 pigment { color rgb <0.332, 0.950, 0.944> } finish { phong 0.3 } }
sphere { <-0.0215468, -0.0219222, 0.00475496>, 0.003454 pigment { color rgb <0.332, 0.950, 0.944> } finish { phong 0.3 } }
sphere { <-0.0180414, 0.0199719, 0.0153985>, 0.00430455 pigment { color rgb <0.950, 0.764, 0.332> } finish { phong 0.3 } }
sphere { <-0.0175887, 0.0198372, 0.00895899>, 0.00430455 pigment { color rgb <0.950, 0.764, 0.332> } finish { phong 0.3 } }
sphere { <0.004498, -0.00088136, -0.0208517>, 0.00428903 pigment { color rgb <0.584, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0072562, 0.00493093, -0.0208378>, 0.00428903 pigment { color rgb <0.584, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.00251349, 0.0119039, -0.00699553>, 0.00420044 pigment { color rgb <0.332, 0.950, 0.404> } finish { phong 0.3 } }
sphere { <-0.00735023, 0.00790461, -0.00643875>, 0.00420044 pigment { color rgb <0.332, 0.950, 0.404> } finish { phong 0.3 } }
sphere { <0.00713791, -0.0149868, 0.00753926>, 0.00315898 pigment { color rgb <0.950, 0.332, 0.441> } finish { phong 0.3 } }
sphere { <0.00364647, -0.0179167, 0.00883476>, 0.00315898 pigment { color rgb <0.950, 0.332, 0.441> } finish { phong 0.3 } }
sphere { <0.0210314, 0.0124759, -0.00025672>, 0.00404828 pigment { color rgb <0.332, 0.622, 0.950> } finish { phong 0.3 } }
sphere { <0.0163273, 0.00930969, -0.00242936>, 0.00404828 pigment { color rgb <0.332, 0.622, 0.950> } finish { phong 0.3 } }
sphere { <-0.020882, 0.0198777, -0.013531>, 0.00415968 pigment { color rgb <0.802, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0156062, 0.0200423, -0.0102038>, 0.00415968 pigment { color rgb <0.802, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.0184671, -0.0132492, 0.021523>, 0.00353025 pigment { color rgb <0.918, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0214913, -0.0158449, 0.0180362>, 0.00353025 pigment { color rgb <0.918, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.00182714, -0.0215657, 0.021325>, 0.00378433 pigment { color rgb <0.332, 0.950, 0.738> } finish { phong 0.3 } }
sphere { <0.00384897, -0.0215542, 0.0212596>, 0.00378433 pigment { color rgb <0.332, 0.950, 0.738> } finish { phong 0.3 } }
sphere { <-0.00125536, 0.017386, -0.0216072>, 0.00332756 pigment { color rgb <0.950, 0.558, 0.332> } finish { phong 0.3 } }
sphere { <-0.00538348, 0.0146374, -0.0210442>, 0.00332756 pigment { color rgb <0.950, 0.558, 0.332> } finish { phong 0.3 } }
sphere { <0.0157062, 0.010966, 0.00467708>, 0.00327703 pigment { color rgb <0.377, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0193867, 0.00772221, 0.00498522>, 0.00327703 pigment { color rgb <0.377, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0148266, 0.0062807, 0.00977286>, 0.00331873 pigment { color rgb <0.468, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.014312, 0.00366805, 0.00556683>, 0.00331873 pigment { color rgb <0.468, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.0111292, -0.00055577, -0.0172517>, 0.00342023 pigment { color rgb <0.950, 0.332, 0.648> } finish { phong 0.3 } }
sphere { <0.00921631, -0.00531577, -0.0171895>, 0.00342023 pigment { color rgb <0.950, 0.332, 0.648> } finish { phong 0.3 } }
sphere { <0.0204243, -0.00982651, 0.0136671>, 0.00362925 pigment { color rgb <0.332, 0.828, 0.950> } finish { phong 0.3 } }
sphere { <0.0213162, -0.0145255, 0.0110672>, 0.00362925 pigment { color rgb <0.332, 0.828, 0.950> } finish { phong 0.3 } }
sphere { <0.0117046, 0.0197316, 0.0165403>, 0.00405749 pigment { color rgb <0.950, 0.892, 0.332> } finish { phong 0.3 } }
sphere { <0.00563535, 0.0201322, 0.0167548>, 0.00405749 pigment { color rgb <0.950, 0.892, 0.332> } finish { phong 0.3 } }
sphere { <0.00625181, 0.00320395, -0.00252554>, 0.00376095 pigment { color rgb <0.711, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0117603, 0.00325426, -0.00130931>, 0.00376095 pigment { color rgb <0.711, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.0139338, -0.0106802, 0.0159721>, 0.00307946 pigment { color rgb <0.332, 0.950, 0.531> } finish { phong 0.3 } }
sphere { <-0.0111981, -0.0123937, 0.0192762>, 0.00307946 pigment { color rgb <0.332, 0.950, 0.531> } finish { phong 0.3 } }
sphere { <0.0207557, 0.0103606, 0.0114176>, 0.00365801 pigment { color rgb <0.950, 0.351, 0.332> } finish { phong 0.3 } }
sphere { <0.0214, 0.0138747, 0.00725307>, 0.00365801 pigment { color rgb <0.950, 0.351, 0.332> } finish { phong 0.3 } }
sphere { <0.0100794, -0.01986, -0.00827605>, 0.0031169 pigment { color rgb <0.332, 0.494, 0.950> } finish { phong 0.3 } }
sphere { <0.0135705, -0.0221709, -0.010357>, 0.0031169 pigment { color rgb <0.332, 0.494, 0.950> } finish { phong 0.3 } }
sphere { <0.0112127, -0.0180732, -0.0208729>, 0.0041682 pigment { color rgb <0.674, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.0141582, -0.0125582, -0.0209003>, 0.0041682 pigment { color rgb <0.674, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0188765, -0.0184686, -0.0122852>, 0.00375667 pigment { color rgb <0.950, 0.332, 0.854> } finish { phong 0.3 } }
sphere { <-0.0148579, -0.0151837, -0.0100912>, 0.00375667 pigment { color rgb <0.950, 0.332, 0.854> } finish { phong 0.3 } }
sphere { <0.0139889, -0.0138825, 0.0102616>, 0.00360923 pigment { color rgb <0.332, 0.950, 0.865> } finish { phong 0.3 } }
sphere { <0.0168567, -0.0107725, 0.00688317>, 0.00360923 pigment { color rgb <0.332, 0.950, 0.865> } finish { phong 0.3 } }
sphere { <-0.0179176, -0.00928576, -0.00174056>, 0.00295667 pigment { color rgb <0.950, 0.685, 0.332> } finish { phong 0.3 } }
sphere { <-0.0149778, -0.0101674, -0.00494201>, 0.00295667 pigment { color rgb <0.950, 0.685, 0.332> } finish { phong 0.3 } }
sphere { <0.00492473, 0.00364905, 0.0151589>, 0.00303229 pigment { color rgb <0.505, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.00937882, 0.00399647, 0.0160126>, 0.00303229 pigment { color rgb <0.505, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.00310133, 0.0203008, 0.00119022>, 0.00349842 pigment { color rgb <0.340, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.00702786, 0.016932, 0.000312082>, 0.00349842 pigment { color rgb <0.340, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.0133301, -0.00394191, 0.00591706>, 0.00428633 pigment { color rgb <0.950, 0.332, 0.520> } finish { phong 0.3 } }
sphere { <0.0080781, -0.000433229, 0.00471537>, 0.00428633 pigment { color rgb <0.950, 0.332, 0.520> } finish { phong 0.3 } }
sphere { <0.00970749, 0.00849901, -0.00713962>, 0.00418211 pigment { color rgb <0.332, 0.701, 0.950> } finish { phong 0.3 } }
sphere { <0.0140789, 0.00430868, -0.00877815>, 0.00418211 pigment { color rgb <0.332, 0.701, 0.950> } finish { phong 0.3 } }
sphere { <-0.0122643, -0.0169718, 0.0129725>, 0.00322681 pigment { color rgb <0.881, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0138225, -0.0207344, 0.0155882>, 0.00322681 pigment { color rgb <0.881, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0145619, 0.0151359, -0.0171681>, 0.00366336 pigment { color rgb <0.839, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.0104676, 0.0145728, -0.0135466>, 0.00366336 pigment { color rgb <0.839, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.00559685, -0.0093456, -0.00729187>, 0.00372266 pigment { color rgb <0.332, 0.950, 0.659> } finish { phong 0.3 } }
sphere { <-0.000160724, -0.010051, -0.00622794>, 0.00372266 pigment { color rgb <0.332, 0.950, 0.659> } finish { phong 0.3 } }
sphere { <-0.0213863, -0.0208742, -0.0219406>, 0.00307512 pigment { color rgb <0.950, 0.479, 0.332> } finish { phong 0.3 } }
sphere { <-0.0210872, -0.022197, -0.0175318>, 0.00307512 pigment { color rgb <0.950, 0.479, 0.332> } finish { phong 0.3 } }
sphere { <0.0210924, -0.0121326, -0.00469382>, 0.0040108 pigment { color rgb <0.332, 0.366, 0.950> } finish { phong 0.3 } }
sphere { <0.0208309, -0.0165624, -0.000631433>, 0.0040108 pigment { color rgb <0.332, 0.366, 0.950> } finish { phong 0.3 } }
sphere { <-0.0211607, 0.00772295, 5.68334e-05>, 0.00388554 pigment { color rgb <0.547, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0211242, 0.0124508, 0.00346499>, 0.00388554 pigment { color rgb <0.547, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.021571, -0.0189292, -0.0076226>, 0.00341776 pigment { color rgb <0.950, 0.332, 0.727> } finish { phong 0.3 } }
sphere { <0.02161, -0.0220041, -0.0117245>, 0.00341776 pigment { color rgb <0.950, 0.332, 0.727> } finish { phong 0.3 } }
sphere { <0.00587478, -0.013939, -0.00972888>, 0.00431554 pigment { color rgb <0.332, 0.907, 0.950> } finish { phong 0.3 } }
sphere { <0.00758926, -0.00771163, -0.0101578>, 0.00431554 pigment { color rgb <0.332, 0.907, 0.950> } finish { phong 0.3 } }
sphere { <0.0217166, 0.00714113, -0.0213687>, 0.00323442 pigment { color rgb <0.950, 0.813, 0.332> } finish { phong 0.3 } }
sphere { <0.0217676, 0.011913, -0.0204942>, 0.00323442 pigment { color rgb <0.950, 0.813, 0.332> } finish { phong 0.3 } }
sphere { <-0.0136159, 0.00283623, 0.019904>, 0.00310377 pigment { color rgb <0.633, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.016102, 0.0061909, 0.0219633>, 0.00310377 pigment { color rgb <0.633, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.00111373, -0.0188539, -0.00748907>, 0.00322743 pigment { color rgb <0.332, 0.950, 0.452> } finish { phong 0.3 } }
sphere { <-0.0023364, -0.0222497, -0.00753547>, 0.00322743 pigment { color rgb <0.332, 0.950, 0.452> } finish { phong 0.3 } }
sphere { <-0.013159, 0.0206549, -0.0214889>, 0.00353203 pigment { color rgb <0.950, 0.332, 0.393> } finish { phong 0.3 } }
sphere { <-0.00916028, 0.0199344, -0.0180888>, 0.00353203 pigment { color rgb <0.950, 0.332, 0.393> } finish { phong 0.3 } }
sphere { <-0.00183567, 0.00415256, 0.0090652>, 0.0030587 pigment { color rgb <0.332, 0.573, 0.950> } finish { phong 0.3 } }
sphere { <0.000355157, 0.00651405, 0.0123323>, 0.0030587 pigment { color rgb <0.332, 0.573, 0.950> } finish { phong 0.3 } }
sphere { <0.0022614, -0.00495808, 0.010114>, 0.0034662 pigment { color rgb <0.753, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.00530523, -0.00917113, 0.00997936>, 0.0034662 pigment { color rgb <0.753, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0206414, -0.0210761, 0.0181404>, 0.00432381 pigment { color rgb <0.950, 0.332, 0.933> } finish { phong 0.3 } }
sphere { <-0.0171214, -0.0163183, 0.0207933>, 0.00432381 pigment { color rgb <0.950, 0.332, 0.933> } finish { phong 0.3 } }
sphere { <0.00879087, -0.00238641, 0.0127373>, 0.004052 pigment { color rgb <0.332, 0.950, 0.787> } finish { phong 0.3 } }
sphere { <0.0107138, -0.00772037, 0.0149267>, 0.004052 pigment { color rgb <0.332, 0.950, 0.787> } finish { phong 0.3 } }
sphere { <-0.0190357, -0.0138816, 0.00503931>, 0.00435657 pigment { color rgb <0.950, 0.606, 0.332> } finish { phong 0.3 } }
sphere { <-0.0184466, -0.00739875, 0.00561394>, 0.00435657 pigment { color rgb <0.950, 0.606, 0.332> } finish { phong 0.3 } }
sphere { <0.0174292, 0.0201547, 0.00842237>, 0.00410916 pigment { color rgb <0.426, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0127724, 0.0200859, 0.00438484>, 0.00410916 pigment { color rgb <0.426, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.00776584, -0.018001, 0.00161701>, 0.00364419 pigment { color rgb <0.419, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.00483737, -0.0135327, 0.000459998>, 0.00364419 pigment { color rgb <0.419, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.00485745, 0.0203755, 0.0157196>, 0.0037988 pigment { color rgb <0.950, 0.332, 0.599> } finish { phong 0.3 } }
sphere { <-0.0101474, 0.0202626, 0.0136046>, 0.0037988 pigment { color rgb <0.950, 0.332, 0.599> } finish { phong 0.3 } }
sphere { <0.0214499, -0.00675805, -0.0144236>, 0.00365351 pigment { color rgb <0.332, 0.779, 0.950> } finish { phong 0.3 } }
sphere { <0.0214939, -0.0117857, -0.0122431>, 0.00365351 pigment { color rgb <0.332, 0.779, 0.950> } finish { phong 0.3 } }
sphere { <0.00244587, -0.00810025, 0.00394085>, 0.00323823 pigment { color rgb <0.950, 0.940, 0.332> } finish { phong 0.3 } }
sphere { <0.00295418, -0.00702979, -0.000769724>, 0.00323823 pigment { color rgb <0.950, 0.940, 0.332> } finish { phong 0.3 } }
sphere { <0.0202594, 0.0202868, -0.00033288>, 0.00393611 pigment { color rgb <0.760, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0202143, 0.0181828, -0.00584923>, 0.00393611 pigment { color rgb <0.760, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0211601, 0.000102589, -0.0210365>, 0.00383727 pigment { color rgb <0.332, 0.950, 0.580> } finish { phong 0.3 } }
sphere { <0.016472, -0.00323302, -0.0211983>, 0.00383727 pigment { color rgb <0.332, 0.950, 0.580> } finish { phong 0.3 } }
sphere { <-0.0122879, -0.0219924, -0.0108777>, 0.00329345 pigment { color rgb <0.950, 0.400, 0.332> } finish { phong 0.3 } }
sphere { <-0.00738011, -0.0220629, -0.011438>, 0.00329345 pigment { color rgb <0.950, 0.400, 0.332> } finish { phong 0.3 } }
sphere { <0.0142942, -0.0169533, 0.0168184>, 0.00384673 pigment { color rgb <0.332, 0.445, 0.950> } finish { phong 0.3 } }
sphere { <0.0173751, -0.0213056, 0.0146139>, 0.00384673 pigment { color rgb <0.332, 0.445, 0.950> } finish { phong 0.3 } }
sphere { <-0.00637869, 0.0144438, 0.0208092>, 0.00406778 pigment { color rgb <0.626, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.000577765, 0.0163316, 0.0209346>, 0.00406778 pigment { color rgb <0.626, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0211331, -0.0158272, -0.0059124>, 0.00355835 pigment { color rgb <0.950, 0.332, 0.806> } finish { phong 0.3 } }
sphere { <-0.0166187, -0.0162599, -0.00309775>, 0.00355835 pigment { color rgb <0.950, 0.332, 0.806> } finish { phong 0.3 } }
sphere { <-0.00241218, 0.0115466, 0.000214583>, 0.00303145 pigment { color rgb <0.332, 0.950, 0.914> } finish { phong 0.3 } }
sphere { <0.000556397, 0.0147333, -0.00109278>, 0.00303145 pigment { color rgb <0.332, 0.950, 0.914> } finish { phong 0.3 } }
sphere { <-0.0027125, 0.0203648, 0.00819446>, 0.00379548 pigment { color rgb <0.950, 0.734, 0.332> } finish { phong 0.3 } }
sphere { <0.0028816, 0.0204534, 0.00924844>, 0.00379548 pigment { color rgb <0.950, 0.734, 0.332> } finish { phong 0.3 } }
sphere { <-0.00200336, 0.00431629, -0.0208025>, 0.00425909 pigment { color rgb <0.554, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.000700206, 0.0101046, -0.0207758>, 0.00425909 pigment { color rgb <0.554, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.0104408, 0.0126137, 0.0114814>, 0.00337469 pigment { color rgb <0.332, 0.950, 0.374> } finish { phong 0.3 } }
sphere { <-0.0137066, 0.012446, 0.00761741>, 0.00337469 pigment { color rgb <0.332, 0.950, 0.374> } finish { phong 0.3 } }
sphere { <-0.00294596, 0.0202602, -0.0133653>, 0.00424915 pigment { color rgb <0.950, 0.332, 0.472> } finish { phong 0.3 } }
sphere { <0.000396687, 0.0148836, -0.0141023>, 0.00424915 pigment { color rgb <0.950, 0.332, 0.472> } finish { phong 0.3 } }
sphere { <0.00601265, -0.0111058, -0.0167709>, 0.00336735 pigment { color rgb <0.332, 0.652, 0.950> } finish { phong 0.3 } }
sphere { <0.00690508, -0.0114702, -0.0217291>, 0.00336735 pigment { color rgb <0.332, 0.652, 0.950> } finish { phong 0.3 } }
sphere { <-0.00226671, -0.0158115, -0.00252524>, 0.00368031 pigment { color rgb <0.832, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.00357763, -0.0112393, 0.000276949>, 0.00368031 pigment { color rgb <0.832, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.00365499, -0.00146454, -0.00746947>, 0.00369915 pigment { color rgb <0.888, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.00111204, -0.00363647, -0.0092988>, 0.00369915 pigment { color rgb <0.888, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0122504, 0.0145403, 0.00972178>, 0.0036505 pigment { color rgb <0.332, 0.950, 0.708> } finish { phong 0.3 } }
sphere { <0.0133534, 0.0124425, 0.014658>, 0.0036505 pigment { color rgb <0.332, 0.950, 0.708> } finish { phong 0.3 } }
sphere { <0.00894078, -0.0215046, 0.00896181>, 0.00324677 pigment { color rgb <0.950, 0.527, 0.332> } finish { phong 0.3 } }
sphere { <0.0137701, -0.0220779, 0.00870154>, 0.00324677 pigment { color rgb <0.950, 0.527, 0.332> } finish { phong 0.3 } }
sphere { <-0.0210933, 0.00594618, 0.00754244>, 0.00401989 pigment { color rgb <0.347, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.0210302, 0.000412855, 0.00993769>, 0.00401989 pigment { color rgb <0.347, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.00492226, 0.010488, 0.0168874>, 0.00405469 pigment { color rgb <0.498, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.00808551, 0.0137235, 0.0209514>, 0.00405469 pigment { color rgb <0.498, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.00671779, -0.000501235, 0.0194439>, 0.00324209 pigment { color rgb <0.950, 0.332, 0.678> } finish { phong 0.3 } }
sphere { <0.00599117, -0.00470122, 0.0217853>, 0.00324209 pigment { color rgb <0.950, 0.332, 0.678> } finish { phong 0.3 } }
sphere { <0.0132093, 0.0103895, -0.0173543>, 0.0036405 pigment { color rgb <0.332, 0.858, 0.950> } finish { phong 0.3 } }
sphere { <0.00888215, 0.0115523, -0.0142329>, 0.0036405 pigment { color rgb <0.332, 0.858, 0.950> } finish { phong 0.3 } }
sphere { <-0.0188875, -0.0156697, 0.0127511>, 0.00356468 pigment { color rgb <0.950, 0.862, 0.332> } finish { phong 0.3 } }
sphere { <-0.0175236, -0.0200729, 0.0100416>, 0.00356468 pigment { color rgb <0.950, 0.862, 0.332> } finish { phong 0.3 } }
sphere { <0.0219645, 0.00390522, -0.00661462>, 0.00298253 pigment { color rgb <0.681, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0220204, 0.000927263, -0.00995281>, 0.00298253 pigment { color rgb <0.681, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0168341, -0.0174036, -0.0148077>, 0.00423007 pigment { color rgb <0.332, 0.950, 0.501> } finish { phong 0.3 } }
sphere { <0.0202415, -0.0192324, -0.0198382>, 0.00423007 pigment { color rgb <0.332, 0.950, 0.501> } finish { phong 0.3 } }
sphere { <-0.00288325, -0.00755698, -0.0208519>, 0.00434173 pigment { color rgb <0.950, 0.332, 0.344> } finish { phong 0.3 } }
sphere { <-0.00658435, -0.0129141, -0.0207212>, 0.00434173 pigment { color rgb <0.950, 0.332, 0.344> } finish { phong 0.3 } }
sphere { <0.0211563, -0.00483543, 0.00796993>, 0.003984 pigment { color rgb <0.332, 0.524, 0.950> } finish { phong 0.3 } }
sphere { <0.0209588, 0.000837386, 0.00610104>, 0.003984 pigment { color rgb <0.332, 0.524, 0.950> } finish { phong 0.3 } }
sphere { <-0.00160093, -0.0221864, 0.00776902>, 0.00324789 pigment { color rgb <0.704, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.00578319, -0.0202658, 0.00936741>, 0.00324789 pigment { color rgb <0.704, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.0159188, -0.0136553, -0.00894426>, 0.00297682 pigment { color rgb <0.950, 0.332, 0.885> } finish { phong 0.3 } }
sphere { <0.0153257, -0.00948779, -0.00745477>, 0.00297682 pigment { color rgb <0.950, 0.332, 0.885> } finish { phong 0.3 } }
sphere { <0.00852901, 0.00450639, 0.0100318>, 0.00307511 pigment { color rgb <0.332, 0.950, 0.835> } finish { phong 0.3 } }
sphere { <0.00881111, 0.00897722, 0.0111313>, 0.00307511 pigment { color rgb <0.332, 0.950, 0.835> } finish { phong 0.3 } }
sphere { <-0.000425251, -0.0170681, 0.00391979>, 0.00331334 pigment { color rgb <0.950, 0.655, 0.332> } finish { phong 0.3 } }
sphere { <-0.00451954, -0.0196228, 0.00273185>, 0.00331334 pigment { color rgb <0.950, 0.655, 0.332> } finish { phong 0.3 } }
sphere { <0.0218783, 0.0146997, -0.0147839>, 0.00312294 pigment { color rgb <0.475, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0215523, 0.0193626, -0.014477>, 0.00312294 pigment { color rgb <0.475, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0196539, 0.00684856, 0.0213425>, 0.00369972 pigment { color rgb <0.370, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.0147955, 0.0095273, 0.021207>, 0.00369972 pigment { color rgb <0.370, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.016274, -0.0216966, 0.021671>, 0.00343013 pigment { color rgb <0.950, 0.332, 0.550> } finish { phong 0.3 } }
sphere { <0.0213997, -0.0219097, 0.021277>, 0.00343013 pigment { color rgb <0.950, 0.332, 0.550> } finish { phong 0.3 } }
sphere { <0.020579, -0.0064669, 0.0205141>, 0.00375673 pigment { color rgb <0.332, 0.731, 0.950> } finish { phong 0.3 } }
sphere { <0.0212485, -0.000921913, 0.0212619>, 0.00375673 pigment { color rgb <0.332, 0.731, 0.950> } finish { phong 0.3 } }
sphere { <-0.0203393, -0.0016867, -0.0173858>, 0.00390586 pigment { color rgb <0.911, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0211643, -0.00606829, -0.0211867>, 0.00390586 pigment { color rgb <0.911, 0.950, 0.332> } finish { phong 0.3 } }
polygon { 5, <-0.025, 0.00025, -0.025>, <-0.025, 0.00025, 0.025>, <-0.025, 0.03775, 0.025>, <-0.025, 0.03775, -0.025>, <-0.025, 0.00025, -0.025> pigment { color rgbt <0.55, 0.65, 0.8, 0.85> } no_shadow }
cylinder { <-0.025, 0.00025, -0.025>, <-0.025, 0.00025, 0.025>, 0.00024962 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <-0.025, 0.00025, 0.025>, <-0.025, 0.03775, 0.025>, 0.00024962 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <-0.025, 0.03775, 0.025>, <-0.025, 0.03775, -0.025>, 0.00024962 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <-0.025, 0.03775, -0.025>, <-0.025, 0.00025, -0.025>, 0.00024962 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
polygon { 5, <0.025, 0.03775, -0.025>, <0.025, 0.03775, 0.025>, <0.025, 0.00025, 0.025>, <0.025, 0.00025, -0.025>, <0.025, 0.03775, -0.025> pigment { color rgbt <0.55, 0.65, 0.8, 0.85> } no_shadow }
cylinder { <0.025, 0.03775, -0.025>, <0.025, 0.03775, 0.025>, 0.00024962 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <0.025, 0.03775, 0.025>, <0.025, 0.00025, 0.025>, 0.00024962 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <0.025, 0.00025, 0.025>, <0.025, 0.00025, -0.025>, 0.00024962 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <0.025, 0.00025, -0.025>, <0.025, 0.03775, -0.025>, 0.00024962 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
polygon { 5, <-0.025, 0.00025, 0.025>, <0.025, 0.00025, 0.025>, <0.025, 0.03775, 0.025>, <-0.025, 0.03775, 0.025>, <-0.025, 0.00025, 0.025> pigment { color rgbt <0.55, 0.65, 0.8, 0.85> } no_shadow }
cylinder { <-0.025, 0.00025, 0.025>, <0.025, 0.00025, 0.025>, 0.00024962 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <0.025, 0.00025, 0.025>, <0.025, 0.03775, 0.025>, 0.00024962 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <0.025, 0.03775, 0.025>, <-0.025, 0.03775, 0.025>, 0.00024962 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <-0.025, 0.03775, 0.025>, <-0.025, 0.00025, 0.025>, 0.00024962 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
polygon { 5, <-0.025, 0.0241552, 0.025>, <0.025, 0.0241552, 0.025>, <0.025, 0.0241552, -0.025>, <-0.025, 0.0241552, -0.025>, <-0.025, 0.0241552, 0.025> pigment { color rgbt <0.55, 0.65, 0.8, 0.85> } no_shadow }
cylinder { <-0.025, 0.0241552, 0.025>, <0.025, 0.0241552, 0.025>, 0.00024962 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <0.025, 0.0241552, 0.025>, <0.025, 0.0241552, -0.025>, 0.00024962 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <0.025, 0.0241552, -0.025>, <-0.025, 0.0241552, -0.025>, 0.00024962 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <-0.025, 0.0241552, -0.025>, <-0.025, 0.0241552, 0.025>, 0.00024962 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
polygon { 5, <0.025, 0.00025, 0.025>, <0.047544, 0.00025, 0.025>, <0.047544, 0.00025, -0.025>, <0.025, 0.00025, -0.025>, <0.025, 0.00025, 0.025> pigment { color rgbt <0.55, 0.65, 0.8, 0.85> } no_shadow }
cylinder { <0.025, 0.00025, 0.025>, <0.047544, 0.00025, 0.025>, 0.00024962 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <0.047544, 0.00025, 0.025>, <0.047544, 0.00025, -0.025>, 0.00024962 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <0.047544, 0.00025, -0.025>, <0.025, 0.00025, -0.025>, 0.00024962 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <0.025, 0.00025, -0.025>, <0.025, 0.00025, 0.025>, 0.00024962 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
polygon { 5, <-0.025, -0.02525, -0.025>, <-0.025, -0.02525, 0.025>, <-0.025, -0.00025, 0.025>, <-0.025, -0.00025, -0.025>, <-0.025, -0.02525, -0.025> pigment { color rgbt <0.55, 0.65, 0.8, 0.85> } no_shadow }
cylinder { <-0.025, -0.02525, -0.025>, <-0.025, -0.02525, 0.025>, 0.00024962 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <-0.025, -0.02525, 0.025>, <-0.025, -0.00025, 0.025>, 0.00024962 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <-0.025, -0.00025, 0.025>, <-0.025, -0.00025, -0.025>, 0.00024962 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <-0.025, -0.00025, -0.025>, <-0.025, -0.02525, -0.025>, 0.00024962 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
polygon { 5, <0.025, -0.00025, -0.025>, <0.025, -0.00025, 0.025>, <0.025, -0.02525, 0.025>, <0.025, -0.02525, -0.025>, <0.025, -0.00025, -0.025> pigment { color rgbt <0.55, 0.65, 0.8, 0.85> } no_shadow }
cylinder { <0.025, -0.00025, -0.025>, <0.025, -0.00025, 0.025>, 0.00024962 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <0.025, -0.00025, 0.025>, <0.025, -0.02525, 0.025>, 0.00024962 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <0.025, -0.02525, 0.025>, <0.025, -0.02525, -0.025>, 0.00024962 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <0.025, -0.02525, -0.025>, <0.025, -0.00025, -0.025>, 0.00024962 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
polygon { 5, <-0.025, -0.02525, 0.025>, <0.025, -0.02525, 0.025>, <0.025, -0.00025, 0.025>, <-0.025, -0.00025, 0.025>, <-0.025, -0.02525, 0.025> pigment { color rgbt <0.55, 0.65, 0.8, 0.85> } no_shadow }
cylinder { <-0.025, -0.02525, 0.025>, <0.025, -0.02525, 0.025>, 0.00024962 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <0.025, -0.02525, 0.025>, <0.025, -0.00025, 0.025>, 0.00024962 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <0.025, -0.00025, 0.025>, <-0.025, -0.00025, 0.025>, 0.00024962 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <-0.025, -0.00025, 0.025>, <-0.025, -0.02525, 0.025>, 0.00024962 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
polygon { 5, <-0.025, -0.02525, -0.025>, <0.025, -0.02525, -0.025>, <0.025, -0.02525, 0.025>, <-0.025, -0.02525, 0.025>, <-0.025, -0.02525, -0.025> pigment { color rgbt <0.55, 0.65, 0.8, 0.85> } no_shadow }
cylinder { <-0.025, -0.02525, -0.025>, <0.025, -0.02525, -0.025>, 0.00024962 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <0.025, -0.02525, -0.025>, <0.025, -0.02525, 0.025>, 0.00024962 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <0.025, -0.02525, 0.025>, <-0.025, -0.02525, 0.025>, 0.00024962 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <-0.025, -0.02525, 0.025>, <-0.025, -0.02525, -0.025>, 0.00024962 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
polygon { 5, <-0.047544, -0.00025, -0.025>, <-0.025, -0.00025, -0.025>, <-0.025, -0.00025, 0.025>, <-0.047544, -0.00025, 0.025>, <-0.047544, -0.00025, -0.025> pigment { color rgbt <0.55, 0.65, 0.8, 0.85> } no_shadow }
cylinder { <-0.047544, -0.00025, -0.025>, <-0.025, -0.00025, -0.025>, 0.00024962 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <-0.025, -0.00025, -0.025>, <-0.025, -0.00025, 0.025>, 0.00024962 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <-0.025, -0.00025, 0.025>, <-0.047544, -0.00025, 0.025>, 0.00024962 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <-0.047544, -0.00025, 0.025>, <-0.047544, -0.00025, -0.025>, 0.00024962 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
