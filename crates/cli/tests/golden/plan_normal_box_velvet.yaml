format: graspkit.grasps/1
object:
  name: box
  mesh: box.stl
  scale: 1.0
  center_of_mass:
    x: 0.0
    "y": 0.0
    z: 0.0
gripper:
  name: velvet
quality_model:
  mu: 0.5
  edges: 8
  rho: 0.051234753139050904
grasps:
- id: 0
  pose:
    position:
      x: 0.03715809465406236
      "y": -0.009096184820747696
      z: -0.0095569221512621
    orientation:
      x: 0.47607215663061325
      "y": 0.475056604598394
      z: -0.5237568352083295
      w: -0.522833914050224
  joints:
    left_distal_joint: 0.3183237218590416
    left_proximal_joint: -0.1911301759970263
    right_distal_joint: -0.09556508799851315
    right_proximal_joint: -0.1911301759970263
  pregrasp_joints:
    left_distal_joint: -0.10981654594446832
    left_proximal_joint: -0.21963309188893665
    right_distal_joint: -0.10981654594446832
    right_proximal_joint: -0.21963309188893665
  quality:
    epsilon: 0.047063159602023064
    volume: 0.04793140237081896
    force_closure: true
  energy: 7.970638011369845
  contacts:
  - link: left_distal
    point:
      x: -0.013212035287242796
      "y": -0.024155293584417033
      z: -0.03999999910593032
    normal:
      x: -0.0
      "y": -0.0
      z: 1.0
  - link: left_distal
    point:
      x: -0.01321203528724281
      "y": 0.005844649921701146
      z: -0.03999999910593033
    normal:
      x: -0.0
      "y": -0.0
      z: 1.0
  - link: right_distal
    point:
      x: 0.019999999552965164
      "y": 0.0060000179446868095
      z: 0.03999999910593033
    normal:
      x: -0.37295667732447274
      "y": -0.0018006614423964895
      z: -0.9278470102648704
  - link: right_distal
    point:
      x: 0.02002014711801571
      "y": -0.023999941277669322
      z: 0.0400501225093518
    normal:
      x: -0.37295667732447274
      "y": -0.0018006614423964895
      z: -0.9278470102648704
  planner:
    name: normal
    seed: 5
    restart: 9
- id: 1
  pose:
    position:
      x: 0.02725329241096524
      "y": -0.0035836017588386816
      z: -0.029068646785802513
    orientation:
      x: 0.7069337781709412
      "y": -0.04123240637581003
      z: -0.7059035972882276
      w: -0.01564075704557292
  joints:
    left_distal_joint: 0.04083770879943584
    left_proximal_joint: 0.02299638417338215
    right_distal_joint: 0.011498192086691075
    right_proximal_joint: 0.02299638417338215
  pregrasp_joints:
    left_distal_joint: 0.005280779658675572
    left_proximal_joint: 0.010561559317351144
    right_distal_joint: 0.005280779658675572
    right_proximal_joint: 0.010561559317351144
  quality:
    epsilon: 0.0
    volume: 3.669031048017662e-12
    force_closure: false
  energy: 2.4417444932485513
  contacts:
  - link: left_distal
    point:
      x: -0.019999999552965164
      "y": -0.02500000037252903
      z: -0.013282687177103313
    normal:
      x: 0.14379953449209593
      "y": 0.9889576620936793
      z: -0.035839035506841824
  - link: right_distal
    point:
      x: 0.019999999552965164
      "y": 0.025000000372529037
      z: -0.03999999910593033
    normal:
      x: -0.045954932443171254
      "y": -0.9982882132709026
      z: 0.03617716722648578
  planner:
    name: normal
    seed: 5
    restart: 6
- id: 2
  pose:
    position:
      x: 0.02174081219498719
      "y": -0.0035836017588386816
      z: -0.029068646785802513
    orientation:
      x: -0.053022575643936934
      "y": -0.7070919616004411
      z: -0.0045779733551286825
      w: 0.7051160234118091
  joints:
    left_distal_joint: 0.0073357646593769435
    left_proximal_joint: 0.014671529318753887
    right_distal_joint: 0.06721089101096714
    right_proximal_joint: 0.014671529318753887
  pregrasp_joints:
    left_distal_joint: 0.005310438390985439
    left_proximal_joint: 0.010620876781970878
    right_distal_joint: 0.005310438390985439
    right_proximal_joint: 0.010620876781970878
  quality:
    epsilon: 0.0
    volume: 3.777471289763061e-12
    force_closure: false
  energy: 3.032929584975476
  contacts:
  - link: left_distal
    point:
      x: 0.019999999552965164
      "y": 0.02500000037252903
      z: -0.03999999910593033
    normal:
      x: -0.059487536846219824
      "y": -0.9958824276469576
      z: 0.06840631011808489
  - link: right_distal
    point:
      x: -0.019999999552965164
      "y": -0.02500000037252903
      z: -0.012562227684333842
    normal:
      x: 0.16268607953572922
      "y": 0.9843584139271135
      z: -0.06761473549598071
  planner:
    name: normal
    seed: 5
    restart: 6
- id: 3
  pose:
    position:
      x: 0.006687014261857327
      "y": 0.024000920370812785
      z: 0.0226384941774101
    orientation:
      x: 0.44641583399825857
      "y": -0.551750202488215
      z: 0.4669506110102155
      w: 0.527486250140266
  joints:
    left_distal_joint: 0.021428365202329575
    left_proximal_joint: 0.04285673040465915
    right_distal_joint: 0.07488740683353483
    right_proximal_joint: 0.04285673040465915
  pregrasp_joints:
    left_distal_joint: 0.01854717637391856
    left_proximal_joint: 0.03709435274783712
    right_distal_joint: 0.01854717637391856
    right_proximal_joint: 0.03709435274783712
  quality:
    epsilon: 0.0
    volume: 3.4307691126559133e-12
    force_closure: false
  energy: 4.041909786275698
  contacts:
  - link: left_distal
    point:
      x: -0.019999999552965164
      "y": 0.02500000037252903
      z: 0.006422733015763047
    normal:
      x: 0.9938158696868162
      "y": -0.10164188123955764
      z: 0.04470956426448941
  - link: right_distal
    point:
      x: 0.019999999552965164
      "y": -0.02500000037252903
      z: 0.03825258750477254
    normal:
      x: -0.959015219977612
      "y": 0.2800507213438577
      z: -0.04314396048206015
  planner:
    name: normal
    seed: 5
    restart: 15
- id: 4
  pose:
    position:
      x: 0.006687014261857327
      "y": 0.029848371428017183
      z: 0.0226384941774101
    orientation:
      x: 0.5013870672088008
      "y": 0.49839506105885456
      z: -0.5104344280633932
      w: 0.48956109587618846
  joints:
    left_distal_joint: 0.24929155019974855
    left_proximal_joint: 0.03129847161468835
    right_distal_joint: 0.015649235807344175
    right_proximal_joint: 0.03129847161468835
  pregrasp_joints:
    left_distal_joint: 0.005155644035019891
    left_proximal_joint: 0.010311288070039781
    right_distal_joint: 0.005155644035019891
    right_proximal_joint: 0.010311288070039781
  quality:
    epsilon: 0.0
    volume: 1.7301632955057117e-12
    force_closure: false
  energy: 5.467503041974007
  contacts:
  - link: left_distal
    point:
      x: 0.019999999552965164
      "y": -0.015734771594157156
      z: 0.0073979959839142045
    normal:
      x: -1.0
      "y": -0.0
      z: -0.0
  - link: right_distal
    point:
      x: -0.019999999552965164
      "y": -0.01896837044804691
      z: 0.03811818356879172
    normal:
      x: 1.0
      "y": -0.0
      z: -0.0
  planner:
    name: normal
    seed: 5
    restart: 15
- id: 5
  pose:
    position:
      x: 0.03239804543882878
      "y": -0.009096184820747696
      z: -0.0095569221512621
    orientation:
      x: 0.43033241064711425
      "y": -0.40714380536004247
      z: -0.5781296755546663
      w: 0.5610828961451626
  joints:
    left_distal_joint: -0.07096406303991872
    left_proximal_joint: -0.14192812607983743
    right_distal_joint: -0.02461171632097249
    right_proximal_joint: -0.14192812607983743
  pregrasp_joints:
    left_distal_joint: -0.09553400344724067
    left_proximal_joint: -0.19106800689448133
    right_distal_joint: -0.09553400344724067
    right_proximal_joint: -0.19106800689448133
  quality:
    epsilon: 0.0
    volume: 5.969856524858934e-12
    force_closure: false
  energy: 5.758747219342672
  contacts:
  - link: left_distal
    point:
      x: 0.019999999552965164
      "y": -0.025000000372529026
      z: 0.03999999910593033
    normal:
      x: -0.4932729437902026
      "y": 0.03539782669298108
      z: -0.8691540696504624
  - link: right_distal
    point:
      x: -0.019999999552965164
      "y": 0.0071560979630405815
      z: -0.03999999910593033
    normal:
      x: 0.1359935610027237
      "y": -0.040314973443058344
      z: 0.9898891121141216
  planner:
    name: normal
    seed: 5
    restart: 9
- id: 6
  pose:
    position:
      x: 0.030645079430079616
      "y": -0.009220108265176986
      z: -0.034552695806227135
    orientation:
      x: -0.06422883277522415
      "y": -0.6970313567303942
      z: -0.11894237148546302
      w: 0.7041836813220911
  joints:
    left_distal_joint: -0.008818783557170553
    left_proximal_joint: -0.017637567114341106
    right_distal_joint: 0.07141494987049019
    right_proximal_joint: -0.017637567114341106
  pregrasp_joints:
    left_distal_joint: -0.012640133778457796
    left_proximal_joint: -0.025280267556915592
    right_distal_joint: -0.012640133778457796
    right_proximal_joint: -0.025280267556915592
  quality:
    epsilon: 0.0
    volume: 4.688694703150497e-12
    force_closure: false
  energy: 7.16355627031425
  contacts:
  - link: left_distal
    point:
      x: 0.019999999552965164
      "y": 0.02500000037252903
      z: -0.016830404860529277
    normal:
      x: -0.2825279788470759
      "y": -0.9563383764062643
      z: -0.07479873649478816
  - link: right_distal
    point:
      x: -0.019999999552965164
      "y": -0.02500000037252903
      z: -0.03999999910593033
    normal:
      x: 0.3086272276802458
      "y": 0.9482869780430593
      z: 0.07416900706068666
  planner:
    name: normal
    seed: 5
    restart: 8
- id: 7
  pose:
    position:
      x: -0.03104391581446799
      "y": 0.014956848493130127
      z: 0.011974806358879113
    orientation:
      x: 0.5527666315442077
      "y": -0.5780386815386049
      z: 0.4072729829550582
      w: -0.44096377521432534
  joints:
    left_distal_joint: -0.08829817835726922
    left_proximal_joint: -0.17659635671453844
    right_distal_joint: 0.1392447962010245
    right_proximal_joint: -0.17659635671453844
  pregrasp_joints:
    left_distal_joint: -0.1140205213878498
    left_proximal_joint: -0.2280410427756996
    right_distal_joint: -0.1140205213878498
    right_proximal_joint: -0.2280410427756996
  quality:
    epsilon: 0.0
    volume: 6.807154110835256e-12
    force_closure: false
  energy: 8.068720997586086
  contacts:
  - link: left_distal
    point:
      x: -0.019999999552965168
      "y": 0.02500000037252903
      z: -0.039999999105930335
    normal:
      x: 0.5214405885660176
      "y": -0.05079997212459764
      z: 0.8517740753439638
  - link: right_distal
    point:
      x: 0.019999999552965164
      "y": -0.0017412330457633966
      z: 0.03999999910593033
    normal:
      x: -0.24380979752046433
      "y": 0.05773784282868355
      z: -0.9681028479136502
  planner:
    name: normal
    seed: 5
    restart: 3
- id: 8
  pose:
    position:
      x: -0.028943537728141927
      "y": 0.014956848493130127
      z: 0.011974806358879113
    orientation:
      x: -0.5487356463849906
      "y": -0.5778106294132039
      z: -0.4075964628613905
      w: -0.4459699433666426
  joints:
    left_distal_joint: 0.22169874106016468
    left_proximal_joint: -0.19779332571347533
    right_distal_joint: -0.09889666285673766
    right_proximal_joint: -0.19779332571347533
  pregrasp_joints:
    left_distal_joint: -0.12295682584430445
    left_proximal_joint: -0.2459136516886089
    right_distal_joint: -0.12295682584430445
    right_proximal_joint: -0.2459136516886089
  quality:
    epsilon: 0.0
    volume: 7.416124368084589e-12
    force_closure: false
  energy: 8.444985837290016
  contacts:
  - link: left_distal
    point:
      x: 0.019999999552965164
      "y": 0.025000000372529026
      z: 0.03999999910593033
    normal:
      x: -0.2935132234918661
      "y": -0.0650498041923826
      z: -0.9537392256848545
  - link: right_distal
    point:
      x: -0.019999999552965164
      "y": -0.00362294342069284
      z: -0.03999999910593033
    normal:
      x: 0.5402081538405719
      "y": 0.05726363070038576
      z: 0.8395808639572309
  planner:
    name: normal
    seed: 5
    restart: 3
- id: 9
  pose:
    position:
      x: 0.020737262017882535
      "y": -0.009096184820747696
      z: -0.0095569221512621
    orientation:
      x: -0.0394606455906558
      "y": -0.7046670387775879
      z: -0.05868870811685611
      w: 0.7060048565339822
  joints:
    left_distal_joint: -0.030140702799717804
    left_proximal_joint: -0.06028140559943561
    right_distal_joint: 0.3498008806028906
    right_proximal_joint: -0.06028140559943561
  pregrasp_joints:
    left_distal_joint: -0.05231347142132131
    left_proximal_joint: -0.10462694284264262
    right_distal_joint: -0.05231347142132131
    right_proximal_joint: -0.10462694284264262
  quality:
    epsilon: 0.0
    volume: 4.316435314812363e-12
    force_closure: false
  energy: 8.477974379364074
  contacts:
  - link: left_distal
    point:
      x: 0.019999999552965164
      "y": 0.02500000037252903
      z: 0.006378316547500033
    normal:
      x: -0.227345420876959
      "y": -0.9734524013514553
      z: -0.026542078090524238
  - link: right_distal
    point:
      x: -0.019999999552965164
      "y": -0.02500000037252903
      z: -0.024996129118953797
    normal:
      x: 0.41545978393332517
      "y": 0.9092736197249403
      z: 0.024792184380959537
  planner:
    name: normal
    seed: 5
    restart: 9
- id: 10
  pose:
    position:
      x: 0.02969054241336887
      "y": -0.009096184820747696
      z: -0.0095569221512621
    orientation:
      x: 0.7065267841985118
      "y": -0.14018093883884042
      z: -0.6930723659086843
      w: 0.028633952051882974
  joints:
    left_distal_joint: 0.23406773248095214
    left_proximal_joint: -0.08133602230683809
    right_distal_joint: -0.040668011153419045
    right_proximal_joint: -0.08133602230683809
  pregrasp_joints:
    left_distal_joint: -0.054972007587495264
    left_proximal_joint: -0.10994401517499053
    right_distal_joint: -0.054972007587495264
    right_proximal_joint: -0.10994401517499053
  quality:
    epsilon: 0.0
    volume: 4.810260866609204e-12
    force_closure: false
  energy: 8.507273255305288
  contacts:
  - link: left_distal
    point:
      x: -0.01999999955296516
      "y": -0.02500000037252903
      z: 0.009779139881828202
    normal:
      x: 0.3067666025336365
      "y": 0.9244880710042833
      z: -0.22630965101106207
  - link: right_distal
    point:
      x: 0.019999999552965168
      "y": 0.025000000372529033
      z: -0.03334637728980597
    normal:
      x: -0.2773802582677203
      "y": -0.9332061040218254
      z: 0.22844377807184651
  planner:
    name: normal
    seed: 5
    restart: 9
- id: 11
  pose:
    position:
      x: -0.037421649543087895
      "y": 0.013184238423389671
      z: -0.016768505066664923
    orientation:
      x: -0.1051862159466745
      "y": -0.7004817746026504
      z: 0.0965675072139781
      w: -0.6992394868532665
  joints:
    left_distal_joint: 0.10342224790939253
    left_proximal_joint: -0.018686255315120304
    right_distal_joint: -0.009343127657560152
    right_proximal_joint: -0.018686255315120304
  pregrasp_joints:
    left_distal_joint: -0.02111734956281397
    left_proximal_joint: -0.04223469912562794
    right_distal_joint: -0.02111734956281397
    right_proximal_joint: -0.04223469912562794
  quality:
    epsilon: 0.0
    volume: 3.8691976355500675e-12
    force_closure: false
  energy: 8.510364560956518
  contacts:
  - link: left_distal
    point:
      x: 0.017152960556062122
      "y": 0.02500000037252903
      z: -0.0016218522208820939
    normal:
      x: -0.0
      "y": -1.0
      z: 0.0
  - link: right_distal
    point:
      x: -0.019999999552965164
      "y": -0.02500000037252903
      z: -0.03223989525876579
    normal:
      x: 0.3091836482230753
      "y": 0.9509302408818135
      z: 0.01171104811388729
  planner:
    name: normal
    seed: 5
    restart: 10
- id: 12
  pose:
    position:
      x: -0.031498392577541
      "y": 0.02356471926113079
      z: -0.008072248858795171
    orientation:
      x: -0.3796598181713583
      "y": -0.4820236943733366
      z: -0.5173520639397123
      w: -0.5965387015660352
  joints:
    left_distal_joint: -0.06519079518175387
    left_proximal_joint: -0.14040226994730626
    right_distal_joint: -0.07020113497365313
    right_proximal_joint: -0.14040226994730626
  pregrasp_joints:
    left_distal_joint: -0.08884881264715588
    left_proximal_joint: -0.17769762529431177
    right_distal_joint: -0.08884881264715588
    right_proximal_joint: -0.17769762529431177
  quality:
    epsilon: 0.0
    volume: 1.015576185868945e-11
    force_closure: false
  energy: 8.555706580651592
  contacts:
  - link: left_distal
    point:
      x: -0.019999999552965164
      "y": 0.02500000037252903
      z: 0.03999999910593033
    normal:
      x: 0.4435402687153871
      "y": -0.1633477469567008
      z: -0.8812431807350635
  - link: right_distal
    point:
      x: 0.019999999552965164
      "y": 0.0023910587909178466
      z: -0.03999999910593033
    normal:
      x: -0.04333485665770698
      "y": 0.18208478590084437
      z: 0.9823274509764552
  planner:
    name: normal
    seed: 5
    restart: 14
- id: 13
  pose:
    position:
      x: -0.032133070912170075
      "y": 0.02356471926113079
      z: -0.008072248858795171
    orientation:
      x: 0.4704308828572198
      "y": -0.40042731092564177
      z: 0.582801826236723
      w: -0.5279155088214182
  joints:
    left_distal_joint: -0.01839563177292003
    left_proximal_joint: -0.14394192569909178
    right_distal_joint: -0.07197096284954589
    right_proximal_joint: -0.14394192569909178
  pregrasp_joints:
    left_distal_joint: -0.08181141423355676
    left_proximal_joint: -0.1636228284671135
    right_distal_joint: -0.08181141423355676
    right_proximal_joint: -0.1636228284671135
  quality:
    epsilon: 0.0
    volume: 1.0217895785459297e-11
    force_closure: false
  energy: 8.587785625723669
  contacts:
  - link: left_distal
    point:
      x: 0.01999999955296516
      "y": 0.004404499013524629
      z: -0.03999999910593032
    normal:
      x: -0.07849886167600922
      "y": 0.1251649509862452
      z: 0.9890256132983523
  - link: right_distal
    point:
      x: -0.01999999955296516
      "y": 0.02500000037252903
      z: 0.03999999910593032
    normal:
      x: 0.44110553052919804
      "y": -0.1126776416416242
      z: -0.8903536713074403
  planner:
    name: normal
    seed: 5
    restart: 14
- id: 14
  pose:
    position:
      x: -0.033578040331477634
      "y": 0.014956848493130127
      z: 0.011974806358879113
    orientation:
      x: -0.7040017315922614
      "y": 0.10572176323566104
      z: -0.699158715012795
      w: -0.06619336760656269
  joints:
    left_distal_joint: -0.033904844489960055
    left_proximal_joint: -0.06780968897992011
    right_distal_joint: 0.3022635596648175
    right_proximal_joint: -0.06780968897992011
  pregrasp_joints:
    left_distal_joint: -0.03873401449841185
    left_proximal_joint: -0.0774680289968237
    right_distal_joint: -0.03873401449841185
    right_proximal_joint: -0.0774680289968237
  quality:
    epsilon: 0.0
    volume: 3.523286401127956e-12
    force_closure: false
  energy: 9.169259664069303
  contacts:
  - link: left_distal
    point:
      x: -0.01999999955296516
      "y": -0.025000000372529026
      z: -0.005302055796766151
    normal:
      x: 0.3387040809573165
      "y": 0.9394007430469042
      z: 0.05296970365958112
  - link: right_distal
    point:
      x: 0.01671316300795917
      "y": 0.025000000372529026
      z: 0.027564933700262306
    normal:
      x: -0.0
      "y": -1.0
      z: 0.0
  planner:
    name: normal
    seed: 5
    restart: 3
- id: 15
  pose:
    position:
      x: -0.032527645977604394
      "y": 0.014956848493130127
      z: 0.011974806358879113
    orientation:
      x: -0.07736899908231996
      "y": -0.7008186957460294
      z: 0.09409120943443221
      w: -0.7028613220123867
  joints:
    left_distal_joint: 0.31219151653055677
    left_proximal_joint: -0.06634417624650327
    right_distal_joint: -0.033172088123251633
    right_proximal_joint: -0.06634417624650327
  pregrasp_joints:
    left_distal_joint: -0.040431808627639454
    left_proximal_joint: -0.08086361725527891
    right_distal_joint: -0.040431808627639454
    right_proximal_joint: -0.08086361725527891
  quality:
    epsilon: 0.0
    volume: 3.642215300018405e-12
    force_closure: false
  energy: 9.221021875293793
  contacts:
  - link: left_distal
    point:
      x: 0.017374618650004163
      "y": 0.02500000037252903
      z: -0.0032687764649431614
    normal:
      x: -0.0
      "y": -1.0
      z: 0.0
  - link: right_distal
    point:
      x: -0.019999999552965164
      "y": -0.02500000037252903
      z: 0.02793122135322346
    normal:
      x: 0.3359493367522402
      "y": 0.941612747790943
      z: -0.022438278305611792
  planner:
    name: normal
    seed: 5
    restart: 3
- id: 16
  pose:
    position:
      x: -0.007621343881572773
      "y": 0.017284174005641785
      z: 0.03877060599224983
    orientation:
      x: -0.7410469199946634
      "y": -0.6705742697668873
      z: 0.02304478230270161
      w: 0.025466627213867228
  joints:
    left_distal_joint: -0.010314659354092672
    left_proximal_joint: -0.020629318708185344
    right_distal_joint: 0.4745210673241563
    right_proximal_joint: -0.020629318708185344
  pregrasp_joints:
    left_distal_joint: -0.03320763459434817
    left_proximal_joint: -0.06641526918869634
    right_distal_joint: -0.03320763459434817
    right_proximal_joint: -0.06641526918869634
  quality:
    epsilon: 0.0
    volume: 2.4557767747574354e-12
    force_closure: false
  energy: 9.515226904642844
  contacts:
  - link: left_distal
    point:
      x: 0.019999999552965164
      "y": -0.0005555655888452964
      z: -0.013634483420473412
    normal:
      x: -1.0
      "y": -0.0
      z: -0.0
  - link: right_distal
    point:
      x: -0.019999999552965164
      "y": 0.02500000037252903
      z: -0.0009647510077422788
    normal:
      x: 0.9221201403616784
      "y": -0.09230042338162125
      z: 0.37573272226801346
  planner:
    name: normal
    seed: 5
    restart: 0
- id: 17
  pose:
    position:
      x: 0.03581191144744643
      "y": -0.016027642191720932
      z: 0.024503295499218328
    orientation:
      x: 0.699115642905398
      "y": -0.07363709660328505
      z: -0.7032620976590722
      w: -0.10600621606760563
  joints:
    left_distal_joint: 0.31199018583369426
    left_proximal_joint: -0.064799604521627
    right_distal_joint: -0.0323998022608135
    right_proximal_joint: -0.064799604521627
  pregrasp_joints:
    left_distal_joint: -0.04243543562208546
    left_proximal_joint: -0.08487087124417092
    right_distal_joint: -0.04243543562208546
    right_proximal_joint: -0.08487087124417092
  quality:
    epsilon: 0.0
    volume: 3.548910753569765e-12
    force_closure: false
  energy: 9.709646767441201
  contacts:
  - link: left_distal
    point:
      x: -0.014147300305131802
      "y": -0.02500000037252903
      z: 0.009072890587741984
    normal:
      x: -0.0
      "y": 1.0
      z: -0.0
  - link: right_distal
    point:
      x: 0.019999999552965168
      "y": 0.025000000372529033
      z: 0.039999999105930335
    normal:
      x: -0.34478513422984325
      "y": -0.9376819828360781
      z: -0.043309471004727096
  planner:
    name: normal
    seed: 5
    restart: 4
- id: 18
  pose:
    position:
      x: -0.007621343881572773
      "y": 0.017284174005641785
      z: 0.05091002371897644
    orientation:
      x: 0.7043154914428323
      "y": -0.7061487091568501
      z: -0.05151431714852503
      w: 0.0513805819203817
  joints:
    left_distal_joint: 0.6052378739845288
    left_proximal_joint: -0.039574268682913256
    right_distal_joint: -0.019787134341456628
    right_proximal_joint: -0.039574268682913256
  pregrasp_joints:
    left_distal_joint: -0.030304853616229532
    left_proximal_joint: -0.060609707232459065
    right_distal_joint: -0.030304853616229532
    right_proximal_joint: -0.060609707232459065
  quality:
    epsilon: 0.0
    volume: 0.004332593915718418
    force_closure: false
  energy: 9.712798743169095
  contacts:
  - link: left_distal
    point:
      x: -0.019999999552965168
      "y": 0.025000000372529033
      z: 0.015529942031939513
    normal:
      x: 0.913077933175424
      "y": -0.002373507201842262
      z: 0.4077781926631914
  - link: right_distal
    point:
      x: 0.019999999552965164
      "y": 0.0022123227936204186
      z: -0.0041454431640665125
    normal:
      x: -1.0
      "y": -0.0
      z: -0.0
  - link: left_distal
    point:
      x: -0.019999999552965164
      "y": 0.00231645439231902
      z: 0.015529942031939501
    normal:
      x: 1.0
      "y": -0.0
      z: -0.0
  planner:
    name: normal
    seed: 5
    restart: 0
- id: 19
  pose:
    position:
      x: -0.03343474896149977
      "y": 0.013184238423389671
      z: -0.016768505066664923
    orientation:
      x: -0.7062896853995112
      "y": -0.014049689544494072
      z: -0.7069671889300827
      w: 0.03398352980871093
  joints:
    left_distal_joint: -0.06256136344682575
    left_proximal_joint: -0.1251227268936515
    right_distal_joint: 0.7549843618871328
    right_proximal_joint: -0.1251227268936515
  pregrasp_joints:
    left_distal_joint: -0.0674639166264886
    left_proximal_joint: -0.1349278332529772
    right_distal_joint: -0.0674639166264886
    right_proximal_joint: -0.1349278332529772
  quality:
    epsilon: 0.0
    volume: 2.949006877234657e-12
    force_closure: false
  energy: 10.040231012240843
  contacts:
  - link: left_distal
    point:
      x: -0.019999999552965164
      "y": -0.02500000037252903
      z: -0.03285185853217471
    normal:
      x: 0.11944914064191284
      "y": 0.9924453521408679
      z: 0.028002246586600547
  - link: right_distal
    point:
      x: -0.00014316845056396368
      "y": 0.02500000037252903
      z: -0.0014291488710902744
    normal:
      x: -0.0
      "y": -1.0
      z: -0.0
  planner:
    name: normal
    seed: 5
    restart: 10
