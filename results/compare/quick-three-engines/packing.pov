// Written by shearbox (report/povray_snapshot.cpp): the packing, spheres coloured by body.
#version 3.7;
global_settings { assumed_gamma 1.0 }
background { color rgb <1, 1, 1> }
camera { location <0.0709913, 0.0662444, -0.109258> look_at <0, 0.00617485, -4.08814e-05> right x*640/480 angle 40 }
light_source { <0.124735, 0.38038, -0.187143> color rgb <1, 1, 1> }
light_source { <0.0709913, 0.0662444, -0.109258> color rgb <0.4, 0.4, 0.4> shadowless }
sphere { <-0.015217, -0.0216447, 0.0212618>, 0.00375231 pigment { color rgb <0.950, 0.332, 0.332> } finish { phong 0.3 } }
sphere { <-0.0206973, -0.021561, 0.0199817>, 0.00375231 pigment { color rgb <0.950, 0.332, 0.332> } finish { phong 0.3 } }
sphere { <-0.00909042, 0.0210001, 0.00638197>, 0.00401433 pigment { color rgb <0.332, 0.513, 0.950> } finish { phong 0.3 } }
sphere { <-0.00375284, 0.0203337, 0.00367556>, 0.00401433 pigment { color rgb <0.332, 0.513, 0.950> } finish { phong 0.3 } }
sphere { <0.00268814, -0.0210383, -0.00663185>, 0.00434361 pigment { color rgb <0.693, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-4.10841e-05, -0.015454, -0.0085858>, 0.00434361 pigment { color rgb <0.693, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0189859, 0.0210054, -0.00931505>, 0.00357365 pigment { color rgb <0.950, 0.332, 0.873> } finish { phong 0.3 } }
sphere { <-0.0165208, 0.0162731, -0.00880204>, 0.00357365 pigment { color rgb <0.950, 0.332, 0.873> } finish { phong 0.3 } }
sphere { <-0.0214502, 0.00913829, -8.13546e-05>, 0.00357351 pigment { color rgb <0.332, 0.950, 0.847> } finish { phong 0.3 } }
sphere { <-0.0189037, 0.0116294, -0.00408665>, 0.00357351 pigment { color rgb <0.332, 0.950, 0.847> } finish { phong 0.3 } }
sphere { <-0.00959501, -0.00992348, -0.0151843>, 0.00403935 pigment { color rgb <0.950, 0.667, 0.332> } finish { phong 0.3 } }
sphere { <-0.0103918, -0.0148279, -0.0186518>, 0.00403935 pigment { color rgb <0.950, 0.667, 0.332> } finish { phong 0.3 } }
sphere { <-0.0153192, -0.0139538, 0.0207242>, 0.00420668 pigment { color rgb <0.486, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.0155222, -0.0168667, 0.0151304>, 0.00420668 pigment { color rgb <0.486, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.0213536, -0.0032091, -0.00497298>, 0.00368872 pigment { color rgb <0.359, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.016695, -0.00262627, -0.00790092>, 0.00368872 pigment { color rgb <0.359, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.0216299, -0.0219847, -0.0205815>, 0.00334141 pigment { color rgb <0.950, 0.332, 0.539> } finish { phong 0.3 } }
sphere { <0.0216788, -0.0170945, -0.0216791>, 0.00334141 pigment { color rgb <0.950, 0.332, 0.539> } finish { phong 0.3 } }
sphere { <0.00390817, 0.0147504, -0.0208986>, 0.00408482 pigment { color rgb <0.332, 0.719, 0.950> } finish { phong 0.3 } }
sphere { <0.00657414, 0.0122205, -0.0159961>, 0.00408482 pigment { color rgb <0.332, 0.719, 0.950> } finish { phong 0.3 } }
sphere { <-0.0160318, -0.00957632, 0.0131969>, 0.00351486 pigment { color rgb <0.899, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0205085, -0.00679186, 0.0131396>, 0.00351486 pigment { color rgb <0.899, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.0212561, -0.00386664, -0.0158946>, 0.00380912 pigment { color rgb <0.820, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0199834, -0.00340037, -0.010344>, 0.00380912 pigment { color rgb <0.820, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0116816, 0.00742137, -0.018971>, 0.00358912 pigment { color rgb <0.332, 0.950, 0.640> } finish { phong 0.3 } }
sphere { <0.0164015, 0.00787366, -0.0215209>, 0.00358912 pigment { color rgb <0.332, 0.950, 0.640> } finish { phong 0.3 } }
sphere { <0.0188682, -0.00490418, 0.00609893>, 0.00369898 pigment { color rgb <0.950, 0.460, 0.332> } finish { phong 0.3 } }
sphere { <0.0212909, -0.00238848, 0.00178767>, 0.00369898 pigment { color rgb <0.950, 0.460, 0.332> } finish { phong 0.3 } }
sphere { <-0.000407731, 0.0213435, -0.00465214>, 0.00356138 pigment { color rgb <0.332, 0.385, 0.950> } finish { phong 0.3 } }
sphere { <-0.00425724, 0.0213437, -0.00835605>, 0.00356138 pigment { color rgb <0.332, 0.385, 0.950> } finish { phong 0.3 } }
sphere { <0.0144693, -0.00412055, -0.0144666>, 0.00316821 pigment { color rgb <0.565, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.0158008, -0.0086823, -0.0145088>, 0.00316821 pigment { color rgb <0.565, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.0106437, 0.0016797, -0.0144559>, 0.00386748 pigment { color rgb <0.950, 0.332, 0.745> } finish { phong 0.3 } }
sphere { <0.00577516, -0.00142408, -0.0150198>, 0.00386748 pigment { color rgb <0.950, 0.332, 0.745> } finish { phong 0.3 } }
sphere { <-0.0209248, -0.0118258, -0.00998807>, 0.00411604 pigment { color rgb <0.332, 0.926, 0.950> } finish { phong 0.3 } }
sphere { <-0.0173381, -0.00814185, -0.0134061>, 0.00411604 pigment { color rgb <0.332, 0.926, 0.950> } finish { phong 0.3 } }
sphere { <-0.00384571, 0.01499, -0.00340694>, 0.00392065 pigment { color rgb <0.950, 0.794, 0.332> } finish { phong 0.3 } }
sphere { <-0.00892112, 0.0160825, -0.00616964>, 0.00392065 pigment { color rgb <0.950, 0.794, 0.332> } finish { phong 0.3 } }
sphere { <-0.00142587, -0.000332759, 0.0128632>, 0.00421688 pigment { color rgb <0.614, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.00389615, -0.000753944, 0.0162556>, 0.00421688 pigment { color rgb <0.614, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.00941986, -0.00601753, -0.0093077>, 0.00302043 pigment { color rgb <0.332, 0.950, 0.434> } finish { phong 0.3 } }
sphere { <-0.0102497, -0.00371318, -0.00549612>, 0.00302043 pigment { color rgb <0.332, 0.950, 0.434> } finish { phong 0.3 } }
sphere { <-0.0219602, -0.00287444, -0.0147521>, 0.00304303 pigment { color rgb <0.950, 0.332, 0.411> } finish { phong 0.3 } }
sphere { <-0.0219752, -4.50871e-05, -0.0111703>, 0.00304303 pigment { color rgb <0.950, 0.332, 0.411> } finish { phong 0.3 } }
sphere { <0.0157083, -0.00531909, 0.0214141>, 0.00364898 pigment { color rgb <0.332, 0.592, 0.950> } finish { phong 0.3 } }
sphere { <0.0206365, -0.00293775, 0.0213935>, 0.00364898 pigment { color rgb <0.332, 0.592, 0.950> } finish { phong 0.3 } }
sphere { <0.0119151, 0.00947702, 0.00163097>, 0.00310399 pigment { color rgb <0.772, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.0108738, 0.00655719, 0.00510492>, 0.00310399 pigment { color rgb <0.772, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.0217149, 0.0106881, -0.0184507>, 0.00334346 pigment { color rgb <0.948, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0182917, 0.00938118, -0.0150264>, 0.00334346 pigment { color rgb <0.948, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0140719, 0.00135988, -0.00511801>, 0.00299403 pigment { color rgb <0.332, 0.950, 0.768> } finish { phong 0.3 } }
sphere { <0.0152562, 0.00127764, -0.00944933>, 0.00299403 pigment { color rgb <0.332, 0.950, 0.768> } finish { phong 0.3 } }
sphere { <-0.0213861, 0.000783213, 0.0213754>, 0.00367769 pigment { color rgb <0.950, 0.588, 0.332> } finish { phong 0.3 } }
sphere { <-0.0205223, -0.000227916, 0.0160215>, 0.00367769 pigment { color rgb <0.950, 0.588, 0.332> } finish { phong 0.3 } }
sphere { <-0.0128937, -0.00221055, 0.00870022>, 0.00396753 pigment { color rgb <0.408, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.00887927, -0.00643888, 0.00750704>, 0.00396753 pigment { color rgb <0.408, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0155584, -0.0222627, 0.0110557>, 0.00298796 pigment { color rgb <0.438, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.0126562, -0.0222628, 0.00764032>, 0.00298796 pigment { color rgb <0.438, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0108897, 0.00675875, 0.00462739>, 0.00438271 pigment { color rgb <0.950, 0.332, 0.618> } finish { phong 0.3 } }
sphere { <-0.0147533, 0.00558592, 0.0098154>, 0.00438271 pigment { color rgb <0.950, 0.332, 0.618> } finish { phong 0.3 } }
sphere { <0.0150473, -0.0214982, 0.0211105>, 0.00379806 pigment { color rgb <0.332, 0.798, 0.950> } finish { phong 0.3 } }
sphere { <0.0186767, -0.0171084, 0.0212273>, 0.00379806 pigment { color rgb <0.332, 0.798, 0.950> } finish { phong 0.3 } }
sphere { <-0.0193419, -0.0215742, -0.0168619>, 0.0037816 pigment { color rgb <0.950, 0.922, 0.332> } finish { phong 0.3 } }
sphere { <-0.0212442, -0.0199941, -0.011757>, 0.0037816 pigment { color rgb <0.950, 0.922, 0.332> } finish { phong 0.3 } }
sphere { <-0.00953513, -0.0218272, -0.00686943>, 0.00350466 pigment { color rgb <0.742, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.0102264, -0.0218108, -0.0120807>, 0.00350466 pigment { color rgb <0.742, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.00834587, -0.0217497, -0.0206004>, 0.0035658 pigment { color rgb <0.332, 0.950, 0.561> } finish { phong 0.3 } }
sphere { <-0.0136253, -0.0215713, -0.0214394>, 0.0035658 pigment { color rgb <0.332, 0.950, 0.561> } finish { phong 0.3 } }
sphere { <0.0160316, 0.00224655, 0.0217071>, 0.00329429 pigment { color rgb <0.950, 0.381, 0.332> } finish { phong 0.3 } }
sphere { <0.0125096, 0.00564203, 0.0210111>, 0.00329429 pigment { color rgb <0.950, 0.381, 0.332> } finish { phong 0.3 } }
sphere { <-0.00651828, -0.0124857, -0.00266579>, 0.00369851 pigment { color rgb <0.332, 0.464, 0.950> } finish { phong 0.3 } }
sphere { <-0.00436923, -0.0144997, 0.00203561>, 0.00369851 pigment { color rgb <0.332, 0.464, 0.950> } finish { phong 0.3 } }
sphere { <-0.018707, 0.0213581, 0.0111921>, 0.00371885 pigment { color rgb <0.644, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0168595, 0.0193153, 0.016043>, 0.00371885 pigment { color rgb <0.644, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0173831, 0.00713847, 0.0210569>, 0.00401792 pigment { color rgb <0.950, 0.332, 0.824> } finish { phong 0.3 } }
sphere { <-0.0210264, 0.00774202, 0.016294>, 0.00401792 pigment { color rgb <0.950, 0.332, 0.824> } finish { phong 0.3 } }
sphere { <0.0136175, -0.000438072, 0.00971481>, 0.00411996 pigment { color rgb <0.332, 0.950, 0.896> } finish { phong 0.3 } }
sphere { <0.0170085, 0.00447106, 0.00810457>, 0.00411996 pigment { color rgb <0.332, 0.950, 0.896> } finish { phong 0.3 } }
sphere { <0.00389495, -0.00757408, -0.0211729>, 0.00390145 pigment { color rgb <0.950, 0.715, 0.332> } finish { phong 0.3 } }
sphere { <-0.00177101, -0.00869777, -0.0202336>, 0.00390145 pigment { color rgb <0.950, 0.715, 0.332> } finish { phong 0.3 } }
sphere { <-0.0208091, -0.00242539, 0.00684879>, 0.00418399 pigment { color rgb <0.535, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.0208316, 0.00182009, 0.00222673>, 0.00418399 pigment { color rgb <0.535, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.00269609, 0.00455319, -0.0140606>, 0.00395936 pigment { color rgb <0.332, 0.950, 0.355> } finish { phong 0.3 } }
sphere { <-0.00494812, 0.000998682, -0.00986944>, 0.00395936 pigment { color rgb <0.332, 0.950, 0.355> } finish { phong 0.3 } }
sphere { <0.000951845, 0.0111967, -0.0091972>, 0.00326956 pigment { color rgb <0.950, 0.332, 0.490> } finish { phong 0.3 } }
sphere { <0.00268251, 0.0108934, -0.0046184>, 0.00326956 pigment { color rgb <0.950, 0.332, 0.490> } finish { phong 0.3 } }
sphere { <-0.0211849, 0.013842, -0.0208853>, 0.00388342 pigment { color rgb <0.332, 0.670, 0.950> } finish { phong 0.3 } }
sphere { <-0.0212898, 0.0147996, -0.0151404>, 0.00388342 pigment { color rgb <0.332, 0.670, 0.950> } finish { phong 0.3 } }
sphere { <0.000211472, -0.00584686, 0.00510073>, 0.00419434 pigment { color rgb <0.851, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.00318491, -0.00283355, 0.000446501>, 0.00419434 pigment { color rgb <0.851, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0209804, -0.00835231, -0.0209291>, 0.0041511 pigment { color rgb <0.869, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.0179342, -0.00292624, -0.0207065>, 0.0041511 pigment { color rgb <0.869, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.00905345, 0.0210816, 0.0161528>, 0.00339832 pigment { color rgb <0.332, 0.950, 0.689> } finish { phong 0.3 } }
sphere { <0.0101673, 0.019809, 0.0209615>, 0.00339832 pigment { color rgb <0.332, 0.950, 0.689> } finish { phong 0.3 } }
sphere { <-0.00367179, -0.0137113, -0.0157626>, 0.00315672 pigment { color rgb <0.950, 0.509, 0.332> } finish { phong 0.3 } }
sphere { <-0.00311861, -0.0154852, -0.0201178>, 0.00315672 pigment { color rgb <0.950, 0.509, 0.332> } finish { phong 0.3 } }
sphere { <0.0106331, -0.00731279, 0.0152255>, 0.00423094 pigment { color rgb <0.332, 0.336, 0.950> } finish { phong 0.3 } }
sphere { <0.00665438, -0.00701515, 0.0102901>, 0.00423094 pigment { color rgb <0.332, 0.336, 0.950> } finish { phong 0.3 } }
sphere { <0.00411167, 0.0207855, 0.00162313>, 0.00425835 pigment { color rgb <0.517, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.0101054, 0.0202096, 0.00375476>, 0.00425835 pigment { color rgb <0.517, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0025393, -0.0218732, 0.005642>, 0.00336531 pigment { color rgb <0.950, 0.332, 0.697> } finish { phong 0.3 } }
sphere { <3.20157e-06, -0.0219714, 0.0100018>, 0.00336531 pigment { color rgb <0.950, 0.332, 0.697> } finish { phong 0.3 } }
sphere { <-0.0214877, -0.0114311, 0.0177203>, 0.00311638 pigment { color rgb <0.332, 0.877, 0.950> } finish { phong 0.3 } }
sphere { <-0.0218855, -0.0135704, 0.0135831>, 0.00311638 pigment { color rgb <0.332, 0.877, 0.950> } finish { phong 0.3 } }
sphere { <0.0141346, 0.00170204, 0.0018221>, 0.00340015 pigment { color rgb <0.950, 0.843, 0.332> } finish { phong 0.3 } }
sphere { <0.00959361, 0.00102376, -0.000398522>, 0.00340015 pigment { color rgb <0.950, 0.843, 0.332> } finish { phong 0.3 } }
sphere { <0.00396416, -0.00763146, 0.0207906>, 0.00429853 pigment { color rgb <0.663, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.00238057, -0.00877863, 0.02074>, 0.00429853 pigment { color rgb <0.663, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.00218321, 0.0136137, 0.007061>, 0.00349953 pigment { color rgb <0.332, 0.950, 0.483> } finish { phong 0.3 } }
sphere { <0.000338185, 0.0143416, 0.0025148>, 0.00349953 pigment { color rgb <0.332, 0.950, 0.483> } finish { phong 0.3 } }
sphere { <-0.017431, 0.00933737, -0.0168156>, 0.00305226 pigment { color rgb <0.950, 0.332, 0.363> } finish { phong 0.3 } }
sphere { <-0.0148171, 0.0124817, -0.0188754>, 0.00305226 pigment { color rgb <0.950, 0.332, 0.363> } finish { phong 0.3 } }
sphere { <0.0103562, -0.0210357, -0.0200204>, 0.00381151 pigment { color rgb <0.332, 0.543, 0.950> } finish { phong 0.3 } }
sphere { <0.0124298, -0.0215685, -0.0147192>, 0.00381151 pigment { color rgb <0.332, 0.543, 0.950> } finish { phong 0.3 } }
sphere { <-0.00929059, 0.0142168, -0.0173555>, 0.00315131 pigment { color rgb <0.723, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.00772412, 0.0153961, -0.0216566>, 0.00315131 pigment { color rgb <0.723, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.00389989, -0.00834139, -0.0112694>, 0.00432508 pigment { color rgb <0.950, 0.332, 0.903> } finish { phong 0.3 } }
sphere { <0.00825781, -0.0101082, -0.00679992>, 0.00432508 pigment { color rgb <0.950, 0.332, 0.903> } finish { phong 0.3 } }
sphere { <-0.000449367, -0.0134191, 0.00898818>, 0.00420415 pigment { color rgb <0.332, 0.950, 0.817> } finish { phong 0.3 } }
sphere { <-0.00277665, -0.00859156, 0.012312>, 0.00420415 pigment { color rgb <0.332, 0.950, 0.817> } finish { phong 0.3 } }
sphere { <0.0204454, 0.0213843, -0.0093573>, 0.00369368 pigment { color rgb <0.950, 0.636, 0.332> } finish { phong 0.3 } }
sphere { <0.0149241, 0.021002, -0.00909852>, 0.00369368 pigment { color rgb <0.950, 0.636, 0.332> } finish { phong 0.3 } }
sphere { <0.00663122, 0.00655147, 0.000732964>, 0.00302396 pigment { color rgb <0.456, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.00652371, 0.0059824, -0.00376585>, 0.00302396 pigment { color rgb <0.456, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.00436254, 0.00976407, 0.00654973>, 0.00402394 pigment { color rgb <0.389, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.00936406, 0.0130404, 0.00737583>, 0.00402394 pigment { color rgb <0.389, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.00665514, -0.00304209, -0.0159586>, 0.00370481 pigment { color rgb <0.950, 0.332, 0.569> } finish { phong 0.3 } }
sphere { <-0.00133272, -0.00203458, -0.0171993>, 0.00370481 pigment { color rgb <0.950, 0.332, 0.569> } finish { phong 0.3 } }
sphere { <-0.00898656, -0.0136066, 0.010678>, 0.00397724 pigment { color rgb <0.332, 0.749, 0.950> } finish { phong 0.3 } }
sphere { <-0.0087203, -0.0122264, 0.0164759>, 0.00397724 pigment { color rgb <0.332, 0.749, 0.950> } finish { phong 0.3 } }
sphere { <-0.00850162, -0.00692315, -0.0217435>, 0.00333327 pigment { color rgb <0.929, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0132288, -0.00850928, -0.0213739>, 0.00333327 pigment { color rgb <0.929, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.00745483, -0.0029091, -0.00809044>, 0.00297873 pigment { color rgb <0.790, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0117885, -0.00345666, -0.00903042>, 0.00297873 pigment { color rgb <0.790, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.0220447, 0.0157222, 0.00641754>, 0.00295619 pigment { color rgb <0.332, 0.950, 0.610> } finish { phong 0.3 } }
sphere { <-0.0220433, 0.0152966, 0.00200374>, 0.00295619 pigment { color rgb <0.332, 0.950, 0.610> } finish { phong 0.3 } }
sphere { <-0.0176847, 0.00498256, -0.00973031>, 0.00375508 pigment { color rgb <0.950, 0.430, 0.332> } finish { phong 0.3 } }
sphere { <-0.0211281, 0.00413213, -0.00535471>, 0.00375508 pigment { color rgb <0.950, 0.430, 0.332> } finish { phong 0.3 } }
sphere { <0.00365374, 0.0163466, 0.00990468>, 0.00309946 pigment { color rgb <0.332, 0.415, 0.950> } finish { phong 0.3 } }
sphere { <0.00101842, 0.020012, 0.0087935>, 0.00309946 pigment { color rgb <0.332, 0.415, 0.950> } finish { phong 0.3 } }
sphere { <0.0111695, -0.00323553, -0.0197718>, 0.00316043 pigment { color rgb <0.595, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.00723782, -0.00164782, -0.021892>, 0.00316043 pigment { color rgb <0.595, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0136832, 0.000178786, -0.0144898>, 0.00412772 pigment { color rgb <0.950, 0.332, 0.776> } finish { phong 0.3 } }
sphere { <-0.0111543, 0.00141152, -0.0200052>, 0.00412772 pigment { color rgb <0.950, 0.332, 0.776> } finish { phong 0.3 } }
sphere { <-0.00866028, -0.0210542, 0.000878946>, 0.00434607 pigment { color rgb <0.332, 0.950, 0.944> } finish { phong 0.3 } }
sphere { <-0.0130513, -0.0163592, -0.000204479>, 0.00434607 pigment { color rgb <0.332, 0.950, 0.944> } finish { phong 0.3 } }
sphere { <0.00260099, 0.0114388, 0.0211091>, 0.00393437 pigment { color rgb <0.950, 0.764, 0.332> } finish { phong 0.3 } }
sphere { <0.00337748, 0.0172891, 0.0211071>, 0.00393437 pigment { color rgb <0.950, 0.764, 0.332> } finish { phong 0.3 } }
sphere { <-0.013862, 0.00584718, -0.00287554>, 0.00375094 pigment { color rgb <0.584, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.0124986, 0.00950912, -0.00692374>, 0.00375094 pigment { color rgb <0.584, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.00602638, 0.0118547, 0.0136378>, 0.003612 pigment { color rgb <0.332, 0.950, 0.404> } finish { phong 0.3 } }
sphere { <-0.0099725, 0.0140724, 0.0106604>, 0.003612 pigment { color rgb <0.332, 0.950, 0.404> } finish { phong 0.3 } }
sphere { <-0.00764269, 0.000951522, 0.000243468>, 0.00383627 pigment { color rgb <0.950, 0.332, 0.441> } finish { phong 0.3 } }
sphere { <-0.013165, -0.000313275, 0.0012524>, 0.00383627 pigment { color rgb <0.950, 0.332, 0.441> } finish { phong 0.3 } }
sphere { <-0.00621149, 0.0111254, -0.0115912>, 0.00418155 pigment { color rgb <0.332, 0.622, 0.950> } finish { phong 0.3 } }
sphere { <-0.0106148, 0.00771248, -0.0144729>, 0.00418155 pigment { color rgb <0.332, 0.622, 0.950> } finish { phong 0.3 } }
sphere { <0.0146874, -0.0145571, -0.0209558>, 0.00410201 pigment { color rgb <0.802, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.0173674, -0.0155768, -0.0155117>, 0.00410201 pigment { color rgb <0.802, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0122645, 0.0217897, -0.0208459>, 0.00308343 pigment { color rgb <0.918, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.0145961, 0.0179528, -0.0219565>, 0.00308343 pigment { color rgb <0.918, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.0115091, 0.0213491, -0.0106811>, 0.00387369 pigment { color rgb <0.332, 0.950, 0.738> } finish { phong 0.3 } }
sphere { <-0.00763086, 0.0201169, -0.0148288>, 0.00387369 pigment { color rgb <0.332, 0.950, 0.738> } finish { phong 0.3 } }
sphere { <0.010751, -0.0220394, -0.00451424>, 0.00324677 pigment { color rgb <0.950, 0.558, 0.332> } finish { phong 0.3 } }
sphere { <0.00753827, -0.0220133, -0.000854124>, 0.00324677 pigment { color rgb <0.950, 0.558, 0.332> } finish { phong 0.3 } }
sphere { <0.0114749, 0.000162752, 0.0170589>, 0.00354204 pigment { color rgb <0.377, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.00944052, -0.00194375, 0.021492>, 0.00354204 pigment { color rgb <0.377, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0207213, -0.0155404, 0.00409921>, 0.00422104 pigment { color rgb <0.468, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.0208161, -0.0158208, -0.00222543>, 0.00422104 pigment { color rgb <0.468, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.0163934, 0.0207724, 0.0174047>, 0.00392557 pigment { color rgb <0.950, 0.332, 0.648> } finish { phong 0.3 } }
sphere { <0.0209805, 0.0209604, 0.021092>, 0.00392557 pigment { color rgb <0.950, 0.332, 0.648> } finish { phong 0.3 } }
sphere { <-0.000613315, 0.00603645, 0.000159664>, 0.00429951 pigment { color rgb <0.332, 0.828, 0.950> } finish { phong 0.3 } }
sphere { <-0.00530602, 0.00721567, -0.00410424>, 0.00429951 pigment { color rgb <0.332, 0.828, 0.950> } finish { phong 0.3 } }
sphere { <0.015159, 0.0182785, 0.0100356>, 0.00402134 pigment { color rgb <0.950, 0.892, 0.332> } finish { phong 0.3 } }
sphere { <0.0209883, 0.0176931, 0.0114713>, 0.00402134 pigment { color rgb <0.950, 0.892, 0.332> } finish { phong 0.3 } }
sphere { <-0.0218954, -0.0156322, -0.00347403>, 0.00310931 pigment { color rgb <0.711, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.0219124, -0.0155971, 0.00118977>, 0.00310931 pigment { color rgb <0.711, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.0134527, 0.0198043, 0.000767464>, 0.00318273 pigment { color rgb <0.332, 0.950, 0.531> } finish { phong 0.3 } }
sphere { <-0.0165356, 0.018174, 0.00402777>, 0.00318273 pigment { color rgb <0.332, 0.950, 0.531> } finish { phong 0.3 } }
sphere { <-0.0182528, -0.0060739, 0.0210131>, 0.00400309 pigment { color rgb <0.950, 0.351, 0.332> } finish { phong 0.3 } }
sphere { <-0.0122731, -0.00661375, 0.0210939>, 0.00400309 pigment { color rgb <0.950, 0.351, 0.332> } finish { phong 0.3 } }
sphere { <0.0122506, -0.0163105, -0.000337607>, 0.00406497 pigment { color rgb <0.332, 0.494, 0.950> } finish { phong 0.3 } }
sphere { <0.0155969, -0.0212415, 0.000953308>, 0.00406497 pigment { color rgb <0.332, 0.494, 0.950> } finish { phong 0.3 } }
sphere { <-0.0173413, -0.014999, -0.0214754>, 0.00349141 pigment { color rgb <0.674, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0199123, -0.0145451, -0.0169354>, 0.00349141 pigment { color rgb <0.674, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.00353578, 0.016708, -0.00744724>, 0.00306553 pigment { color rgb <0.950, 0.332, 0.854> } finish { phong 0.3 } }
sphere { <0.00696524, 0.0141431, -0.00912172>, 0.00306553 pigment { color rgb <0.950, 0.332, 0.854> } finish { phong 0.3 } }
sphere { <-0.0148342, -0.0209667, 0.00687692>, 0.00431713 pigment { color rgb <0.332, 0.950, 0.865> } finish { phong 0.3 } }
sphere { <-0.0207166, -0.0189383, 0.00867063>, 0.00431713 pigment { color rgb <0.332, 0.950, 0.865> } finish { phong 0.3 } }
sphere { <-0.0191806, -0.0215252, -0.00083824>, 0.00379672 pigment { color rgb <0.950, 0.685, 0.332> } finish { phong 0.3 } }
sphere { <-0.0166591, -0.0208429, -0.00589893>, 0.00379672 pigment { color rgb <0.950, 0.685, 0.332> } finish { phong 0.3 } }
sphere { <-0.00345649, 0.013379, -0.0177655>, 0.00306129 pigment { color rgb <0.505, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.002522, 0.0122535, -0.0221181>, 0.00306129 pigment { color rgb <0.505, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.00768332, -0.0186287, 0.0208071>, 0.00417541 pigment { color rgb <0.340, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.00242345, -0.0155931, 0.0192755>, 0.00417541 pigment { color rgb <0.340, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.00760363, 0.0137188, 0.0152821>, 0.00415764 pigment { color rgb <0.950, 0.332, 0.520> } finish { phong 0.3 } }
sphere { <0.0135198, 0.011746, 0.0153107>, 0.00415764 pigment { color rgb <0.950, 0.332, 0.520> } finish { phong 0.3 } }
sphere { <-0.0214644, 0.0104502, -0.00993418>, 0.00292417 pigment { color rgb <0.332, 0.701, 0.950> } finish { phong 0.3 } }
sphere { <-0.0221343, 0.00806758, -0.0135554>, 0.00292417 pigment { color rgb <0.332, 0.701, 0.950> } finish { phong 0.3 } }
sphere { <-0.00460521, -0.0202283, 0.0216502>, 0.0033753 pigment { color rgb <0.881, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.00850575, -0.0218906, 0.0188833>, 0.0033753 pigment { color rgb <0.881, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.00740935, -0.0213075, 0.0111372>, 0.00400022 pigment { color rgb <0.839, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.00381775, -0.0180743, 0.014694>, 0.00400022 pigment { color rgb <0.839, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0125684, 0.0163356, -0.014065>, 0.00378491 pigment { color rgb <0.332, 0.950, 0.659> } finish { phong 0.3 } }
sphere { <0.018202, 0.0159992, -0.0134471>, 0.00378491 pigment { color rgb <0.332, 0.950, 0.659> } finish { phong 0.3 } }
sphere { <0.012707, -0.0123402, 0.0211383>, 0.00389624 pigment { color rgb <0.950, 0.479, 0.332> } finish { phong 0.3 } }
sphere { <0.0135337, -0.014936, 0.0159677>, 0.00389624 pigment { color rgb <0.950, 0.479, 0.332> } finish { phong 0.3 } }
sphere { <0.0113668, 0.00640861, -0.00824039>, 0.00363082 pigment { color rgb <0.332, 0.366, 0.950> } finish { phong 0.3 } }
sphere { <0.00653813, 0.00666439, -0.0107464>, 0.00363082 pigment { color rgb <0.332, 0.366, 0.950> } finish { phong 0.3 } }
sphere { <-0.0214547, 0.0088309, 0.00704033>, 0.00359935 pigment { color rgb <0.547, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0171908, 0.011519, 0.00510567>, 0.00359935 pigment { color rgb <0.547, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.00799158, 0.00531774, 0.0122542>, 0.00437182 pigment { color rgb <0.950, 0.332, 0.727> } finish { phong 0.3 } }
sphere { <0.00547481, 0.00105337, 0.00795481>, 0.00437182 pigment { color rgb <0.950, 0.332, 0.727> } finish { phong 0.3 } }
sphere { <0.0212375, -0.0102962, -0.0198669>, 0.0038601 pigment { color rgb <0.332, 0.907, 0.950> } finish { phong 0.3 } }
sphere { <0.0167175, -0.00692129, -0.0211728>, 0.0038601 pigment { color rgb <0.332, 0.907, 0.950> } finish { phong 0.3 } }
sphere { <-0.0030598, -0.00763273, -0.0130653>, 0.00296686 pigment { color rgb <0.950, 0.813, 0.332> } finish { phong 0.3 } }
sphere { <-0.00420057, -0.0096059, -0.00924291>, 0.00296686 pigment { color rgb <0.950, 0.813, 0.332> } finish { phong 0.3 } }
sphere { <-0.0208642, -0.00848415, 0.000745717>, 0.00416349 pigment { color rgb <0.633, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.0207301, -0.0107326, 0.00657063>, 0.00416349 pigment { color rgb <0.633, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.0125348, -0.00807582, 0.000443476>, 0.00425407 pigment { color rgb <0.332, 0.950, 0.452> } finish { phong 0.3 } }
sphere { <-0.0143516, -0.00971904, -0.0054487>, 0.00425407 pigment { color rgb <0.332, 0.950, 0.452> } finish { phong 0.3 } }
sphere { <-0.0213516, 0.00638293, -0.0215123>, 0.00348856 pigment { color rgb <0.950, 0.332, 0.393> } finish { phong 0.3 } }
sphere { <-0.0214804, 0.0030299, -0.0174969>, 0.00348856 pigment { color rgb <0.950, 0.332, 0.393> } finish { phong 0.3 } }
sphere { <-0.0146502, -0.00357259, 0.0152574>, 0.00314216 pigment { color rgb <0.332, 0.573, 0.950> } finish { phong 0.3 } }
sphere { <-0.010532, -0.00566622, 0.014324>, 0.00314216 pigment { color rgb <0.332, 0.573, 0.950> } finish { phong 0.3 } }
sphere { <0.000218706, 0.0072846, 0.0146956>, 0.00385428 pigment { color rgb <0.753, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.00238864, 0.00687591, 0.00955175>, 0.00385428 pigment { color rgb <0.753, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.00687071, 0.00620222, 0.0212226>, 0.00379748 pigment { color rgb <0.950, 0.332, 0.933> } finish { phong 0.3 } }
sphere { <-0.0106533, 0.00732173, 0.0171135>, 0.00379748 pigment { color rgb <0.950, 0.332, 0.933> } finish { phong 0.3 } }
sphere { <0.0155259, 0.0115006, -0.00920619>, 0.00319441 pigment { color rgb <0.332, 0.950, 0.787> } finish { phong 0.3 } }
sphere { <0.0164482, 0.0103265, -0.00465313>, 0.00319441 pigment { color rgb <0.332, 0.950, 0.787> } finish { phong 0.3 } }
sphere { <0.021932, 0.0034246, 0.0195456>, 0.00307043 pigment { color rgb <0.950, 0.606, 0.332> } finish { phong 0.3 } }
sphere { <0.0219559, 0.00545288, 0.0154107>, 0.00307043 pigment { color rgb <0.950, 0.606, 0.332> } finish { phong 0.3 } }
sphere { <-0.00241759, -0.0209588, -0.0151804>, 0.00436916 pigment { color rgb <0.426, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.00186125, -0.0210021, -0.0201444>, 0.00436916 pigment { color rgb <0.426, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0106371, 0.0130848, -0.00376447>, 0.00351675 pigment { color rgb <0.419, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.0070228, 0.0139813, -2.81225e-05>, 0.00351675 pigment { color rgb <0.419, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.00942922, 8.48612e-05, 0.017992>, 0.00361684 pigment { color rgb <0.950, 0.332, 0.599> } finish { phong 0.3 } }
sphere { <-0.0139793, 0.000558781, 0.0209084>, 0.00361684 pigment { color rgb <0.950, 0.332, 0.599> } finish { phong 0.3 } }
sphere { <-0.00842948, 0.0141393, 0.00354916>, 0.0037465 pigment { color rgb <0.332, 0.779, 0.950> } finish { phong 0.3 } }
sphere { <-0.0123988, 0.0129549, -0.00024867>, 0.0037465 pigment { color rgb <0.332, 0.779, 0.950> } finish { phong 0.3 } }
sphere { <-0.00829044, -0.015147, -0.00948361>, 0.00393824 pigment { color rgb <0.950, 0.940, 0.332> } finish { phong 0.3 } }
sphere { <-0.0139295, -0.0155075, -0.0112063>, 0.00393824 pigment { color rgb <0.950, 0.940, 0.332> } finish { phong 0.3 } }
sphere { <-0.0146742, 0.0144174, 0.0210982>, 0.00400618 pigment { color rgb <0.760, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.00993111, 0.0167285, 0.018222>, 0.00400618 pigment { color rgb <0.760, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0207278, 0.00452662, -0.00601605>, 0.00434233 pigment { color rgb <0.332, 0.950, 0.580> } finish { phong 0.3 } }
sphere { <0.0207121, 0.00540389, 0.000438072>, 0.00434233 pigment { color rgb <0.332, 0.950, 0.580> } finish { phong 0.3 } }
sphere { <0.00910816, -0.0174489, -0.00957465>, 0.00362175 pigment { color rgb <0.950, 0.400, 0.332> } finish { phong 0.3 } }
sphere { <0.00572034, -0.0187134, -0.0136289>, 0.00362175 pigment { color rgb <0.950, 0.400, 0.332> } finish { phong 0.3 } }
sphere { <0.0180333, -0.00675298, 0.0151833>, 0.00324102 pigment { color rgb <0.332, 0.445, 0.950> } finish { phong 0.3 } }
sphere { <0.021798, -0.00645736, 0.0121215>, 0.00324102 pigment { color rgb <0.332, 0.445, 0.950> } finish { phong 0.3 } }
sphere { <-0.00166194, 0.00115782, 0.00559016>, 0.00321179 pigment { color rgb <0.626, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <-0.0061344, 9.80814e-05, 0.0070338>, 0.00321179 pigment { color rgb <0.626, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.0152511, 0.0146942, 0.00401426>, 0.00306118 pigment { color rgb <0.950, 0.332, 0.806> } finish { phong 0.3 } }
sphere { <0.0173333, 0.0106117, 0.00430064>, 0.00306118 pigment { color rgb <0.950, 0.332, 0.806> } finish { phong 0.3 } }
sphere { <-0.0148449, 0.0175982, -0.0154794>, 0.00350163 pigment { color rgb <0.332, 0.950, 0.914> } finish { phong 0.3 } }
sphere { <-0.0183595, 0.0214091, -0.0163237>, 0.00350163 pigment { color rgb <0.332, 0.950, 0.914> } finish { phong 0.3 } }
sphere { <-0.00958954, 0.00933813, -0.0217574>, 0.00327327 pigment { color rgb <0.950, 0.734, 0.332> } finish { phong 0.3 } }
sphere { <-0.0141387, 0.00749736, -0.0219129>, 0.00327327 pigment { color rgb <0.950, 0.734, 0.332> } finish { phong 0.3 } }
sphere { <0.0181815, -3.6066e-05, 0.0156047>, 0.0033955 pigment { color rgb <0.554, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0216494, 0.000133931, 0.0118782>, 0.0033955 pigment { color rgb <0.554, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.00298462, 0.0151731, 0.018723>, 0.00327794 pigment { color rgb <0.332, 0.950, 0.374> } finish { phong 0.3 } }
sphere { <0.000322408, 0.0147121, 0.0151137>, 0.00327794 pigment { color rgb <0.332, 0.950, 0.374> } finish { phong 0.3 } }
sphere { <0.0211662, -0.0216343, -0.0128271>, 0.00368455 pigment { color rgb <0.950, 0.332, 0.472> } finish { phong 0.3 } }
sphere { <0.0201044, -0.0216228, -0.00740325>, 0.00368455 pigment { color rgb <0.950, 0.332, 0.472> } finish { phong 0.3 } }
sphere { <-0.00108469, -0.00444974, -0.00617573>, 0.00378183 pigment { color rgb <0.332, 0.652, 0.950> } finish { phong 0.3 } }
sphere { <-0.00472401, -0.00548649, -0.00194955>, 0.00378183 pigment { color rgb <0.332, 0.652, 0.950> } finish { phong 0.3 } }
sphere { <0.00285826, -0.0222773, 0.0168926>, 0.00303827 pigment { color rgb <0.832, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.00151682, -0.0223, 0.021248>, 0.00303827 pigment { color rgb <0.832, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.0138364, -0.0120048, 0.00573461>, 0.00359638 pigment { color rgb <0.888, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0175022, -0.011079, 0.00958257>, 0.00359638 pigment { color rgb <0.888, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.0162173, 0.0155788, 0.0100933>, 0.00299239 pigment { color rgb <0.332, 0.950, 0.708> } finish { phong 0.3 } }
sphere { <-0.0179076, 0.01174, 0.0116914>, 0.00299239 pigment { color rgb <0.332, 0.950, 0.708> } finish { phong 0.3 } }
sphere { <0.0211617, 0.0035207, -0.0175175>, 0.00389174 pigment { color rgb <0.950, 0.527, 0.332> } finish { phong 0.3 } }
sphere { <0.0176504, 0.000591918, -0.0211466>, 0.00389174 pigment { color rgb <0.950, 0.527, 0.332> } finish { phong 0.3 } }
sphere { <0.00169429, 0.0082411, -0.0220534>, 0.00297688 pigment { color rgb <0.347, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.000666739, 0.00930569, -0.0178403>, 0.00297688 pigment { color rgb <0.347, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0220389, 0.00947584, 0.00784202>, 0.00304744 pigment { color rgb <0.498, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.0186529, 0.0110875, 0.010456>, 0.00304744 pigment { color rgb <0.498, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.000785174, 0.0166962, -0.0140316>, 0.00349318 pigment { color rgb <0.950, 0.332, 0.678> } finish { phong 0.3 } }
sphere { <-0.000956905, 0.0197406, -0.0179242>, 0.00349318 pigment { color rgb <0.950, 0.332, 0.678> } finish { phong 0.3 } }
sphere { <0.00668332, -0.0144707, -0.0199554>, 0.0038777 pigment { color rgb <0.332, 0.858, 0.950> } finish { phong 0.3 } }
sphere { <0.009569, -0.0125877, -0.0152693>, 0.0038777 pigment { color rgb <0.332, 0.858, 0.950> } finish { phong 0.3 } }
sphere { <0.0135848, -0.00487589, -0.00228652>, 0.00400355 pigment { color rgb <0.950, 0.862, 0.332> } finish { phong 0.3 } }
sphere { <0.0116503, -0.00501018, 0.00339709>, 0.00400355 pigment { color rgb <0.950, 0.862, 0.332> } finish { phong 0.3 } }
sphere { <0.0182073, 0.0138497, 0.0212563>, 0.00378171 pigment { color rgb <0.681, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0212609, 0.0120424, 0.0168306>, 0.00378171 pigment { color rgb <0.681, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.0213107, -0.0101471, 0.0203795>, 0.00372631 pigment { color rgb <0.332, 0.950, 0.501> } finish { phong 0.3 } }
sphere { <0.0212309, -0.0129672, 0.0155543>, 0.00372631 pigment { color rgb <0.332, 0.950, 0.501> } finish { phong 0.3 } }
sphere { <0.00133825, -0.010619, -0.00182565>, 0.00424945 pigment { color rgb <0.950, 0.332, 0.344> } finish { phong 0.3 } }
sphere { <0.00637773, -0.0109939, 0.00205934>, 0.00424945 pigment { color rgb <0.950, 0.332, 0.344> } finish { phong 0.3 } }
sphere { <0.00510457, 0.00502772, -0.0179715>, 0.00328945 pigment { color rgb <0.332, 0.524, 0.950> } finish { phong 0.3 } }
sphere { <0.00253818, 0.00231367, -0.0211954>, 0.00328945 pigment { color rgb <0.332, 0.524, 0.950> } finish { phong 0.3 } }
sphere { <0.0171611, -0.0107827, -0.00767784>, 0.00412775 pigment { color rgb <0.704, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.0209239, -0.00772878, -0.00382409>, 0.00412775 pigment { color rgb <0.704, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.0173959, 0.0157004, -0.020917>, 0.00372022 pigment { color rgb <0.950, 0.332, 0.885> } finish { phong 0.3 } }
sphere { <0.0119659, 0.0144693, -0.0212896>, 0.00372022 pigment { color rgb <0.950, 0.332, 0.885> } finish { phong 0.3 } }
sphere { <0.00765066, -0.0151229, 0.00909774>, 0.00413943 pigment { color rgb <0.332, 0.950, 0.835> } finish { phong 0.3 } }
sphere { <0.00459623, -0.0185794, 0.00494122>, 0.00413943 pigment { color rgb <0.332, 0.950, 0.835> } finish { phong 0.3 } }
sphere { <0.0217088, 0.012949, -0.00739125>, 0.00329244 pigment { color rgb <0.950, 0.655, 0.332> } finish { phong 0.3 } }
sphere { <0.0217091, 0.0134273, -0.00247581>, 0.00329244 pigment { color rgb <0.950, 0.655, 0.332> } finish { phong 0.3 } }
sphere { <0.0032578, 0.00104898, -0.00583625>, 0.00328275 pigment { color rgb <0.475, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <0.000722238, 0.00481432, -0.00774419>, 0.00328275 pigment { color rgb <0.475, 0.332, 0.950> } finish { phong 0.3 } }
sphere { <-0.00280233, -0.00045813, 0.020937>, 0.00366964 pigment { color rgb <0.370, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.00035054, 0.00403231, 0.0213778>, 0.00366964 pigment { color rgb <0.370, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.0101702, -0.0220295, 0.0145008>, 0.003241 pigment { color rgb <0.950, 0.332, 0.550> } finish { phong 0.3 } }
sphere { <0.00718004, -0.0221414, 0.0106692>, 0.003241 pigment { color rgb <0.950, 0.332, 0.550> } finish { phong 0.3 } }
sphere { <0.0158094, 0.0183533, -0.0019597>, 0.00410575 pigment { color rgb <0.332, 0.731, 0.950> } finish { phong 0.3 } }
sphere { <0.0208831, 0.0207626, 0.000566457>, 0.00410575 pigment { color rgb <0.332, 0.731, 0.950> } finish { phong 0.3 } }
sphere { <0.0216775, -0.0219978, 0.0124167>, 0.0032618 pigment { color rgb <0.911, 0.950, 0.332> } finish { phong 0.3 } }
sphere { <0.0217469, -0.0220174, 0.0173089>, 0.0032618 pigment { color rgb <0.911, 0.950, 0.332> } finish { phong 0.3 } }
polygon { 5, <-0.025, 0.00025, -0.025>, <-0.025, 0.00025, 0.025>, <-0.025, 0.03775, 0.025>, <-0.025, 0.03775, -0.025>, <-0.025, 0.00025, -0.025> pigment { color rgbt <0.55, 0.65, 0.8, 0.85> } no_shadow }
cylinder { <-0.025, 0.00025, -0.025>, <-0.025, 0.00025, 0.025>, 0.00024947 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <-0.025, 0.00025, 0.025>, <-0.025, 0.03775, 0.025>, 0.00024947 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <-0.025, 0.03775, 0.025>, <-0.025, 0.03775, -0.025>, 0.00024947 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <-0.025, 0.03775, -0.025>, <-0.025, 0.00025, -0.025>, 0.00024947 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
polygon { 5, <0.025, 0.03775, -0.025>, <0.025, 0.03775, 0.025>, <0.025, 0.00025, 0.025>, <0.025, 0.00025, -0.025>, <0.025, 0.03775, -0.025> pigment { color rgbt <0.55, 0.65, 0.8, 0.85> } no_shadow }
cylinder { <0.025, 0.03775, -0.025>, <0.025, 0.03775, 0.025>, 0.00024947 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <0.025, 0.03775, 0.025>, <0.025, 0.00025, 0.025>, 0.00024947 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <0.025, 0.00025, 0.025>, <0.025, 0.00025, -0.025>, 0.00024947 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <0.025, 0.00025, -0.025>, <0.025, 0.03775, -0.025>, 0.00024947 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
polygon { 5, <-0.025, 0.00025, 0.025>, <0.025, 0.00025, 0.025>, <0.025, 0.03775, 0.025>, <-0.025, 0.03775, 0.025>, <-0.025, 0.00025, 0.025> pigment { color rgbt <0.55, 0.65, 0.8, 0.85> } no_shadow }
cylinder { <-0.025, 0.00025, 0.025>, <0.025, 0.00025, 0.025>, 0.00024947 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <0.025, 0.00025, 0.025>, <0.025, 0.03775, 0.025>, 0.00024947 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <0.025, 0.03775, 0.025>, <-0.025, 0.03775, 0.025>, 0.00024947 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <-0.025, 0.03775, 0.025>, <-0.025, 0.00025, 0.025>, 0.00024947 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
polygon { 5, <-0.025, 0.0248322, 0.025>, <0.025, 0.0248322, 0.025>, <0.025, 0.0248322, -0.025>, <-0.025, 0.0248322, -0.025>, <-0.025, 0.0248322, 0.025> pigment { color rgbt <0.55, 0.65, 0.8, 0.85> } no_shadow }
cylinder { <-0.025, 0.0248322, 0.025>, <0.025, 0.0248322, 0.025>, 0.00024947 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <0.025, 0.0248322, 0.025>, <0.025, 0.0248322, -0.025>, 0.00024947 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <0.025, 0.0248322, -0.025>, <-0.025, 0.0248322, -0.025>, 0.00024947 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <-0.025, 0.0248322, -0.025>, <-0.025, 0.0248322, 0.025>, 0.00024947 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
polygon { 5, <0.025, 0.00025, 0.025>, <0.047544, 0.00025, 0.025>, <0.047544, 0.00025, -0.025>, <0.025, 0.00025, -0.025>, <0.025, 0.00025, 0.025> pigment { color rgbt <0.55, 0.65, 0.8, 0.85> } no_shadow }
cylinder { <0.025, 0.00025, 0.025>, <0.047544, 0.00025, 0.025>, 0.00024947 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <0.047544, 0.00025, 0.025>, <0.047544, 0.00025, -0.025>, 0.00024947 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <0.047544, 0.00025, -0.025>, <0.025, 0.00025, -0.025>, 0.00024947 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <0.025, 0.00025, -0.025>, <0.025, 0.00025, 0.025>, 0.00024947 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
polygon { 5, <-0.025, -0.02525, -0.025>, <-0.025, -0.02525, 0.025>, <-0.025, -0.00025, 0.025>, <-0.025, -0.00025, -0.025>, <-0.025, -0.02525, -0.025> pigment { color rgbt <0.55, 0.65, 0.8, 0.85> } no_shadow }
cylinder { <-0.025, -0.02525, -0.025>, <-0.025, -0.02525, 0.025>, 0.00024947 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <-0.025, -0.02525, 0.025>, <-0.025, -0.00025, 0.025>, 0.00024947 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <-0.025, -0.00025, 0.025>, <-0.025, -0.00025, -0.025>, 0.00024947 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <-0.025, -0.00025, -0.025>, <-0.025, -0.02525, -0.025>, 0.00024947 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
polygon { 5, <0.025, -0.00025, -0.025>, <0.025, -0.00025, 0.025>, <0.025, -0.02525, 0.025>, <0.025, -0.02525, -0.025>, <0.025, -0.00025, -0.025> pigment { color rgbt <0.55, 0.65, 0.8, 0.85> } no_shadow }
cylinder { <0.025, -0.00025, -0.025>, <0.025, -0.00025, 0.025>, 0.00024947 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <0.025, -0.00025, 0.025>, <0.025, -0.02525, 0.025>, 0.00024947 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <0.025, -0.02525, 0.025>, <0.025, -0.02525, -0.025>, 0.00024947 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <0.025, -0.02525, -0.025>, <0.025, -0.00025, -0.025>, 0.00024947 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
polygon { 5, <-0.025, -0.02525, 0.025>, <0.025, -0.02525, 0.025>, <0.025, -0.00025, 0.025>, <-0.025, -0.00025, 0.025>, <-0.025, -0.02525, 0.025> pigment { color rgbt <0.55, 0.65, 0.8, 0.85> } no_shadow }
cylinder { <-0.025, -0.02525, 0.025>, <0.025, -0.02525, 0.025>, 0.00024947 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <0.025, -0.02525, 0.025>, <0.025, -0.00025, 0.025>, 0.00024947 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <0.025, -0.00025, 0.025>, <-0.025, -0.00025, 0.025>, 0.00024947 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <-0.025, -0.00025, 0.025>, <-0.025, -0.02525, 0.025>, 0.00024947 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
polygon { 5, <-0.025, -0.02525, -0.025>, <0.025, -0.02525, -0.025>, <0.025, -0.02525, 0.025>, <-0.025, -0.02525, 0.025>, <-0.025, -0.02525, -0.025> pigment { color rgbt <0.55, 0.65, 0.8, 0.85> } no_shadow }
cylinder { <-0.025, -0.02525, -0.025>, <0.025, -0.02525, -0.025>, 0.00024947 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <0.025, -0.02525, -0.025>, <0.025, -0.02525, 0.025>, 0.00024947 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <0.025, -0.02525, 0.025>, <-0.025, -0.02525, 0.025>, 0.00024947 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <-0.025, -0.02525, 0.025>, <-0.025, -0.02525, -0.025>, 0.00024947 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
polygon { 5, <-0.047544, -0.00025, -0.025>, <-0.025, -0.00025, -0.025>, <-0.025, -0.00025, 0.025>, <-0.047544, -0.00025, 0.025>, <-0.047544, -0.00025, -0.025> pigment { color rgbt <0.55, 0.65, 0.8, 0.85> } no_shadow }
cylinder { <-0.047544, -0.00025, -0.025>, <-0.025, -0.00025, -0.025>, 0.00024947 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <-0.025, -0.00025, -0.025>, <-0.025, -0.00025, 0.025>, 0.00024947 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <-0.025, -0.00025, 0.025>, <-0.047544, -0.00025, 0.025>, 0.00024947 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
cylinder { <-0.047544, -0.00025, 0.025>, <-0.047544, -0.00025, -0.025>, 0.00024947 pigment { color rgb <0.15, 0.15, 0.2> } no_shadow }
