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
      x: 0.02973075377359214
      "y": -0.0035836017588386816
      z: -0.029068646785802513
    orientation:
      x: 0.41532330762401015
      "y": 0.4159304508891494
      z: -0.5718407645692539
      w: -0.5722818799719697
  joints:
    left_distal_joint: 0.8606231224789798
    left_proximal_joint: -0.2999450743198394
    right_distal_joint: -0.1499725371599197
    right_proximal_joint: -0.2999450743198394
  pregrasp_joints:
    left_distal_joint: -0.14999999999999997
    left_proximal_joint: -0.29999999999999993
    right_distal_joint: -0.14999999999999997
    right_proximal_joint: -0.29999999999999993
  quality:
    epsilon: 0.04079966986131118
    volume: 0.049870582939081774
    force_closure: true
  energy: 15.962632668668252
  contacts:
  - link: left_distal
    point:
      x: -0.009942167655000007
      "y": 0.011428008416998769
      z: -0.03999999910593033
    normal:
      x: -0.0
      "y": -0.0
      z: 1.0
  - link: left_distal
    point:
      x: -0.009942167655000013
      "y": -0.018571974686828946
      z: -0.03999999910593033
    normal:
      x: -0.0
      "y": -0.0
      z: 1.0
  - link: right_distal
    point:
      x: 0.019999999552965168
      "y": -0.018656914545847707
      z: 0.039999999105930335
    normal:
      x: -0.691870778820818
      "y": 0.0007662994465093553
      z: -0.7220209402773807
  - link: right_distal
    point:
      x: 0.020015908211621147
      "y": 0.011343084733878928
      z: 0.040016601027897496
    normal:
      x: -0.691870778820818
      "y": 0.0007662994465093553
      z: -0.7220209402773807
  planner:
    name: normal
    seed: 5
    restart: 6
- id: 1
  pose:
    position:
      x: 0.024437493130104283
      "y": -0.009096184820747696
      z: -0.0095569221512621
    orientation:
      x: 0.3727280909281623
      "y": -0.5290504703916186
      z: -0.4691541322192603
      w: 0.6008941422855174
  joints:
    left_distal_joint: -0.14999903738498685
    left_proximal_joint: -0.2999980747699737
    right_distal_joint: 0.46600208074966387
    right_proximal_joint: -0.2999980747699737
  pregrasp_joints:
    left_distal_joint: -0.14999999999999997
    left_proximal_joint: -0.29999999999999993
    right_distal_joint: -0.14999999999999997
    right_proximal_joint: -0.29999999999999993
  quality:
    epsilon: 0.0
    volume: 8.830610089497028e-12
    force_closure: false
  energy: 11.916837223698451
  contacts:
  - link: left_distal
    point:
      x: 0.01999999955296516
      "y": 0.02135325012172575
      z: 0.03999999910593032
    normal:
      x: -0.5812455558913201
      "y": -0.23278551562943284
      z: -0.7797207881477379
  - link: right_distal
    point:
      x: -0.01999999955296516
      "y": -0.02500000037252903
      z: -0.03999999910593032
    normal:
      x: 0.3299639888534812
      "y": 0.27005087813163026
      z: 0.9045420328985465
  planner:
    name: normal
    seed: 5
    restart: 9
- id: 2
  pose:
    position:
      x: 0.024437493130104283
      "y": -0.009096184820747696
      z: -0.0095569221512621
    orientation:
      x: 0.49091212854510463
      "y": 0.3323168324050901
      z: -0.6241518428237214
      w: -0.5089256154363964
  joints:
    left_distal_joint: 0.17932487119144463
    left_proximal_joint: -0.23393867611885064
    right_distal_joint: -0.11696933805942532
    right_proximal_joint: -0.23393867611885064
  pregrasp_joints:
    left_distal_joint: -0.14999999999999997
    left_proximal_joint: -0.29999999999999993
    right_distal_joint: -0.14999999999999997
    right_proximal_joint: -0.29999999999999993
  quality:
    epsilon: 0.0
    volume: 8.647130299881388e-12
    force_closure: false
  energy: 12.241665658023106
  contacts:
  - link: left_distal
    point:
      x: -0.019999999552965164
      "y": -0.02500000037252903
      z: -0.03999999910593033
    normal:
      x: 0.25664126286646777
      "y": 0.2653624668972497
      z: 0.9293643114282533
  - link: right_distal
    point:
      x: 0.019999999552965168
      "y": 0.020653342942368546
      z: 0.039999999105930335
    normal:
      x: -0.6171120747286385
      "y": -0.2160431535609078
      z: -0.7566360043135498
  planner:
    name: normal
    seed: 5
    restart: 9
- id: 3
  pose:
    position:
      x: -0.024437493130104283
      "y": 0.014956848493130127
      z: 0.011974806358879113
    orientation:
      x: -0.5265701641340211
      "y": -0.5669846136721861
      z: -0.422526268838994
      w: -0.47193629045017293
  joints:
    left_distal_joint: 0.4621654378384652
    left_proximal_joint: -0.26009077429771416
    right_distal_joint: -0.13004538714885708
    right_proximal_joint: -0.26009077429771416
  pregrasp_joints:
    left_distal_joint: -0.14999999999999997
    left_proximal_joint: -0.29999999999999993
    right_distal_joint: -0.14999999999999997
    right_proximal_joint: -0.29999999999999993
  quality:
    epsilon: 0.0
    volume: 7.552446288345023e-12
    force_closure: false
  energy: 12.517942737418169
  contacts:
  - link: left_distal
    point:
      x: 0.019999999552965168
      "y": 0.025000000372529033
      z: 0.039999999105930335
    normal:
      x: -0.39098478512694557
      "y": -0.08300304990937224
      z: -0.9166468193939136
  - link: right_distal
    point:
      x: -0.019999999552965164
      "y": -0.004810879001804889
      z: -0.03999999910593033
    normal:
      x: 0.5561639118794465
      "y": 0.07494760601438744
      z: 0.8276862687490127
  planner:
    name: normal
    seed: 5
    restart: 3
- id: 4
  pose:
    position:
      x: -0.024437559879616235
      "y": 0.014956848493130127
      z: 0.011974806358879113
    orientation:
      x: 0.5679874027229643
      "y": -0.5251945150152716
      z: 0.47346670569098487
      w: -0.42117729087407013
  joints:
    left_distal_joint: -0.13069860637187955
    left_proximal_joint: -0.2613972127437591
    right_distal_joint: 0.4646383692254177
    right_proximal_joint: -0.2613972127437591
  pregrasp_joints:
    left_distal_joint: -0.14999999999999997
    left_proximal_joint: -0.29999999999999993
    right_distal_joint: -0.14999999999999997
    right_proximal_joint: -0.29999999999999993
  quality:
    epsilon: 0.0
    volume: 7.569884618530218e-12
    force_closure: false
  energy: 12.517986457915793
  contacts:
  - link: left_distal
    point:
      x: -0.019999999552965164
      "y": -0.005095498725144649
      z: -0.03999999910593033
    normal:
      x: 0.5573489414757041
      "y": 0.07924695011710525
      z: 0.8264877968446052
  - link: right_distal
    point:
      x: 0.019999999552965164
      "y": 0.02500000037252903
      z: 0.03999999910593033
    normal:
      x: -0.3915677050800674
      "y": -0.08782479344511751
      z: -0.9159484363186892
  planner:
    name: normal
    seed: 5
    restart: 3
- id: 5
  pose:
    position:
      x: -0.02574128471821178
      "y": 0.013184238423389671
      z: -0.016768505066664923
    orientation:
      x: 0.32101976096010315
      "y": -0.5000000000000001
      z: 0.5000000000000001
      w: -0.6300367553350507
  joints:
    left_distal_joint: 0.5157687588153117
    left_proximal_joint: -0.29483460783958426
    right_distal_joint: -0.14741730391979213
    right_proximal_joint: -0.29483460783958426
  pregrasp_joints:
    left_distal_joint: -0.14999999999999997
    left_proximal_joint: -0.29999999999999993
    right_distal_joint: -0.14999999999999997
    right_proximal_joint: -0.29999999999999993
  quality:
    epsilon: 0.0
    volume: 9.399106798875106e-12
    force_closure: false
  energy: 12.741842957336594
  contacts:
  - link: left_distal
    point:
      x: 0.019999999552965164
      "y": 0.025000000372529026
      z: -0.03999999910593033
    normal:
      x: -0.509921400346197
      "y": -0.26582290731254593
      z: 0.8181187856398853
  - link: right_distal
    point:
      x: -0.01999999955296516
      "y": -0.02103290197909099
      z: 0.03999999910593032
    normal:
      x: 0.686315706105079
      "y": 0.22474922026497454
      z: -0.691706975202487
  planner:
    name: normal
    seed: 5
    restart: 10
- id: 6
  pose:
    position:
      x: -0.02575001074729717
      "y": 0.013184238423389671
      z: -0.016768505066664923
    orientation:
      x: -0.5000001784533573
      "y": -0.3210199858244713
      z: -0.6300366407608816
      w: -0.499999821546579
  joints:
    left_distal_joint: -0.14738712310791013
    left_proximal_joint: -0.29477424621582027
    right_distal_joint: 0.5155249171255037
    right_proximal_joint: -0.29477424621582027
  pregrasp_joints:
    left_distal_joint: -0.14999999999999997
    left_proximal_joint: -0.29999999999999993
    right_distal_joint: -0.14999999999999997
    right_proximal_joint: -0.29999999999999993
  quality:
    epsilon: 0.0
    volume: 9.399667912679252e-12
    force_closure: false
  energy: 12.741852757918032
  contacts:
  - link: left_distal
    point:
      x: -0.019999999552965164
      "y": -0.021032900747398917
      z: 0.03999999910593033
    normal:
      x: 0.686249332234772
      "y": 0.22476857324799912
      z: -0.6917665375597377
  - link: right_distal
    point:
      x: 0.019999999552965164
      "y": 0.02500000037252903
      z: -0.03999999910593033
    normal:
      x: -0.5097629442539997
      "y": -0.26585192703914523
      z: 0.8182080991746946
  planner:
    name: normal
    seed: 5
    restart: 10
- id: 7
  pose:
    position:
      x: 0.006687014261857327
      "y": 0.030454599481765203
      z: 0.0226384941774101
    orientation:
      x: 0.8087338264962188
      "y": -0.015549832265836654
      z: 0.021402506682585722
      w: 0.5875795548732018
  joints:
    left_distal_joint: 0.5811449220263227
    left_proximal_joint: -0.2870673239231109
    right_distal_joint: -0.14353366196155545
    right_proximal_joint: -0.2870673239231109
  pregrasp_joints:
    left_distal_joint: -0.14999999999999997
    left_proximal_joint: -0.29999999999999993
    right_distal_joint: -0.14999999999999997
    right_proximal_joint: -0.29999999999999993
  quality:
    epsilon: 0.0
    volume: 7.455721943636829e-12
    force_closure: false
  energy: 13.212655261289097
  contacts:
  - link: left_distal
    point:
      x: -0.009253572543251858
      "y": -0.0201392955547028
      z: 0.03999999910593033
    normal:
      x: -0.0
      "y": -0.0
      z: -1.0
  - link: right_distal
    point:
      x: 0.019999999552965164
      "y": 0.02500000037252903
      z: -0.03999999910593033
    normal:
      x: -0.0388884185065919
      "y": -0.6777955116157423
      z: 0.7342213122346763
  planner:
    name: normal
    seed: 5
    restart: 15
- id: 8
  pose:
    position:
      x: 0.006687014261857327
      "y": 0.03041186817450531
      z: 0.0226384941774101
    orientation:
      x: -0.02777526790304383
      "y": 0.8054281140728352
      z: -0.590830291036659
      w: -0.037863633575327814
  joints:
    left_distal_joint: -0.14995328485965725
    left_proximal_joint: -0.2999065697193145
    right_distal_joint: 0.6189654752640803
    right_proximal_joint: -0.2999065697193145
  pregrasp_joints:
    left_distal_joint: -0.14999999999999997
    left_proximal_joint: -0.29999999999999993
    right_distal_joint: -0.14999999999999997
    right_proximal_joint: -0.29999999999999993
  quality:
    epsilon: 0.0
    volume: 6.922270570377947e-12
    force_closure: false
  energy: 13.311459348329977
  contacts:
  - link: left_distal
    point:
      x: -0.014281819136600945
      "y": 0.025000000372529033
      z: -0.03999999910593033
    normal:
      x: 0.06833073274446466
      "y": -0.6851889103413008
      z: 0.7251531342467638
  - link: right_distal
    point:
      x: 0.01999999955296516
      "y": -0.01910065362469295
      z: 0.03999999910593032
    normal:
      x: -0.07613098850008884
      "y": 0.5843363973574631
      z: -0.807932575969864
  planner:
    name: normal
    seed: 5
    restart: 15
- id: 9
  pose:
    position:
      x: -0.02928197106785358
      "y": 0.02356471926113079
      z: -0.008072248858795171
    orientation:
      x: 0.40440791387789904
      "y": -0.4266988198324439
      z: 0.563851148046716
      w: -0.5800467560403436
  joints:
    left_distal_joint: -0.05335104811409683
    left_proximal_joint: -0.14083987474441523
    right_distal_joint: -0.07041993737220761
    right_proximal_joint: -0.14083987474441523
  pregrasp_joints:
    left_distal_joint: -0.14999999999999997
    left_proximal_joint: -0.29999999999999993
    right_distal_joint: -0.14999999999999997
    right_proximal_joint: -0.29999999999999993
  quality:
    epsilon: 0.0
    volume: 9.464922698810809e-12
    force_closure: false
  energy: 13.46458914181704
  contacts:
  - link: left_distal
    point:
      x: 0.019999999552965164
      "y": 0.025000000372529033
      z: -0.03999999910593033
    normal:
      x: -0.1196623056223503
      "y": -0.03867886691782646
      z: 0.9920609244734402
  - link: right_distal
    point:
      x: -0.019999999552965164
      "y": 0.006679062544955927
      z: 0.03999999910593033
    normal:
      x: 0.5015595024827142
      "y": 0.033704159328563466
      z: -0.8644663643619965
  planner:
    name: normal
    seed: 5
    restart: 14
- id: 10
  pose:
    position:
      x: -0.04156265161292061
      "y": 0.02356471926113079
      z: -0.008072248858795171
    orientation:
      x: -0.5737182183375749
      "y": -0.49826350946889697
      z: -0.5017304805687397
      w: -0.4133369157812531
  joints:
    left_distal_joint: -0.1479765266180038
    left_proximal_joint: -0.2959530532360076
    right_distal_joint: 0.7606281443801737
    right_proximal_joint: -0.2959530532360076
  pregrasp_joints:
    left_distal_joint: -0.14999999999999997
    left_proximal_joint: -0.29999999999999993
    right_distal_joint: -0.14999999999999997
    right_proximal_joint: -0.29999999999999993
  quality:
    epsilon: 0.0
    volume: 7.564364615743065e-12
    force_closure: false
  energy: 13.532617081768786
  contacts:
  - link: left_distal
    point:
      x: -0.019999999552965164
      "y": 0.0003771772903753915
      z: 0.03999999910593033
    normal:
      x: 0.282423588945826
      "y": 0.15713400025733792
      z: -0.9463328285387155
  - link: right_distal
    point:
      x: -0.008525184550922691
      "y": 0.02500000037252903
      z: -0.039999999105930335
    normal:
      x: -0.30226234680542824
      "y": -0.15614053493649793
      z: 0.9403497259282949
  planner:
    name: normal
    seed: 5
    restart: 14
- id: 11
  pose:
    position:
      x: -0.017358476092397917
      "y": -0.030904568641494292
      z: 0.023317762773971646
    orientation:
      x: 0.03318249546148935
      "y": -0.8077268010133697
      z: -0.5868478719459368
      w: -0.04567178682931071
  joints:
    left_distal_joint: 0.655007521210909
    left_proximal_joint: -0.29999943375587457
    right_distal_joint: -0.14999971687793728
    right_proximal_joint: -0.29999943375587457
  pregrasp_joints:
    left_distal_joint: -0.14999999999999997
    left_proximal_joint: -0.29999999999999993
    right_distal_joint: -0.14999999999999997
    right_proximal_joint: -0.29999999999999993
  quality:
    epsilon: 0.0
    volume: 9.850783107664953e-12
    force_closure: false
  energy: 14.061876167093555
  contacts:
  - link: left_distal
    point:
      x: -0.019999999552965164
      "y": 0.01740029679911346
      z: 0.03999999910593033
    normal:
      x: 0.08841596919423608
      "y": -0.6203331249423675
      z: -0.779339098525591
  - link: right_distal
    point:
      x: 0.004921143563444643
      "y": -0.025000000372529026
      z: -0.03999999910593033
    normal:
      x: -0.08138480077179833
      "y": 0.6919296495305913
      z: 0.7173631397721856
  planner:
    name: normal
    seed: 5
    restart: 12
- id: 12
  pose:
    position:
      x: 0.0251997129224192
      "y": -0.016027642191720932
      z: 0.024503295499218328
    orientation:
      x: 0.5753280778828564
      "y": -0.5687528434366178
      z: -0.4201430745386173
      w: 0.4110931801910825
  joints:
    left_distal_joint: 0.7144985876053371
    left_proximal_joint: -0.29999580979347223
    right_distal_joint: -0.14999790489673612
    right_proximal_joint: -0.29999580979347223
  pregrasp_joints:
    left_distal_joint: -0.14999999999999997
    left_proximal_joint: -0.29999999999999993
    right_distal_joint: -0.14999999999999997
    right_proximal_joint: -0.29999999999999993
  quality:
    epsilon: 0.0
    volume: 7.328655404045196e-12
    force_closure: false
  energy: 14.365781872596713
  contacts:
  - link: left_distal
    point:
      x: -0.019999999552965164
      "y": -0.02500000037252903
      z: 0.03999999910593033
    normal:
      x: 0.6658610923894696
      "y": 0.011802459115592301
      z: -0.7459823775403323
  - link: right_distal
    point:
      x: 0.019999999552965164
      "y": -5.234797306552172e-6
      z: -0.03999999910593033
    normal:
      x: -0.6919151433004175
      "y": -0.011421260908426878
      z: 0.7218884881135206
  planner:
    name: normal
    seed: 5
    restart: 4
- id: 13
  pose:
    position:
      x: 0.030630556597266875
      "y": -0.016027642191720932
      z: 0.024503295499218328
    orientation:
      x: 0.5426838892881986
      "y": 0.577567848882064
      z: -0.4079404122390244
      w: -0.4533146769155331
  joints:
    left_distal_joint: -0.14963075220584865
    left_proximal_joint: -0.2992615044116973
    right_distal_joint: 0.7521725158972201
    right_proximal_joint: -0.2992615044116973
  pregrasp_joints:
    left_distal_joint: -0.14999999999999997
    left_proximal_joint: -0.29999999999999993
    right_distal_joint: -0.14999999999999997
    right_proximal_joint: -0.29999999999999993
  quality:
    epsilon: 0.0
    volume: 6.722999752792637e-12
    force_closure: false
  energy: 15.215360041618439
  contacts:
  - link: left_distal
    point:
      x: 0.019999999552965168
      "y": 0.004255477316951267
      z: -0.039999999105930335
    normal:
      x: -0.6509479218402451
      "y": -0.0613937094744742
      z: 0.7566357217901029
  - link: right_distal
    point:
      x: -0.012904734534472453
      "y": -0.02500000037252903
      z: 0.03999999910593033
    normal:
      x: 0.6539933839043021
      "y": 0.06118164634938772
      z: -0.7540221879755118
  planner:
    name: normal
    seed: 5
    restart: 4
- id: 14
  pose:
    position:
      x: 0.03118521760019092
      "y": 0.020504652681212324
      z: 0.029337184015220594
    orientation:
      x: 0.5579636408431277
      "y": -0.5855298764875471
      z: -0.39642750124137177
      w: 0.4343691695977986
  joints:
    left_distal_joint: 0.8612159587533594
    left_proximal_joint: -0.29999864101409907
    right_distal_joint: -0.14999932050704953
    right_proximal_joint: -0.29999864101409907
  pregrasp_joints:
    left_distal_joint: -0.14999999999999997
    left_proximal_joint: -0.29999999999999993
    right_distal_joint: -0.14999999999999997
    right_proximal_joint: -0.29999999999999993
  quality:
    epsilon: 0.0
    volume: 6.4594122332674896e-12
    force_closure: false
  energy: 16.46478590647757
  contacts:
  - link: left_distal
    point:
      x: -0.00846359567571094
      "y": 0.02500000037252903
      z: 0.03999999910593033
    normal:
      x: -0.6407077688086213
      "y": -0.050894912484265364
      z: -0.7660961185592163
  - link: right_distal
    point:
      x: 0.019999999552965168
      "y": 0.0008652338514416585
      z: -0.039999999105930335
    normal:
      x: -0.6919287910324613
      "y": 0.047857657590057334
      z: 0.7203778125055968
  planner:
    name: normal
    seed: 5
    restart: 2
- id: 15
  pose:
    position:
      x: 0.03530884952106553
      "y": 0.020504652681212324
      z: 0.029337184015220594
    orientation:
      x: 0.593297649261802
      "y": 0.5492152069140096
      z: -0.44537922773115685
      w: -0.3847049510734426
  joints:
    left_distal_joint: -0.14034208357334133
    left_proximal_joint: -0.28068416714668265
    right_distal_joint: 0.7908943971062973
    right_proximal_joint: -0.28068416714668265
  pregrasp_joints:
    left_distal_joint: -0.14999999999999997
    left_proximal_joint: -0.29999999999999993
    right_distal_joint: -0.14999999999999997
    right_proximal_joint: -0.29999999999999993
  quality:
    epsilon: 0.0
    volume: 6.2459604689767055e-12
    force_closure: false
  energy: 17.18665352776408
  contacts:
  - link: left_distal
    point:
      x: 0.019999999552965164
      "y": -0.0019654627294589007
      z: -0.03999999910593033
    normal:
      x: -0.6707247656302335
      "y": 0.07855655015104335
      z: 0.7375345125474706
  - link: right_distal
    point:
      x: -0.00656462524674481
      "y": 0.02500000037252903
      z: 0.03999999910593033
    normal:
      x: -0.6790199665331189
      "y": -0.07775303556303187
      z: -0.7299906509744468
  planner:
    name: normal
    seed: 5
    restart: 2
- id: 16
  pose:
    position:
      x: 0.0419365345332549
      "y": -0.0035836017588386816
      z: -0.029068646785802513
    orientation:
      x: 0.4631011427017305
      "y": -0.41153360433565656
      z: -0.5750131237654523
      w: 0.5343569327971254
  joints:
    left_distal_joint: -0.1404312670230865
    left_proximal_joint: -0.280862534046173
    right_distal_joint: 0.8601423075469665
    right_proximal_joint: -0.280862534046173
  pregrasp_joints:
    left_distal_joint: -0.14999999999999997
    left_proximal_joint: -0.29999999999999993
    right_distal_joint: -0.14999999999999997
    right_proximal_joint: -0.29999999999999993
  quality:
    epsilon: 0.0
    volume: 5.376197318625942e-12
    force_closure: false
  energy: 18.07879968521221
  contacts:
  - link: left_distal
    point:
      x: 0.019999999552965168
      "y": -0.02500000037252903
      z: 0.039999999105930335
    normal:
      x: -0.6106068291265342
      "y": 0.073465173815873
      z: -0.788518971528424
  - link: right_distal
    point:
      x: 0.003982863085786407
      "y": 0.01249981892748938
      z: -0.03999999910593033
    normal:
      x: -0.0
      "y": -0.0
      z: 1.0
  planner:
    name: normal
    seed: 5
    restart: 6
- id: 17
  pose:
    position:
      x: -0.036277404844054145
      "y": 0.013184238423389671
      z: -0.016768505066664923
    orientation:
      x: -0.6724985119639574
      "y": -9.71445146547012e-17
      z: -0.7071067811865476
      w: 0.21850801222441046
  joints:
    left_distal_joint: -0.13088710904121395
    left_proximal_joint: -0.2617742180824279
    right_distal_joint: 1.1318612640172325
    right_proximal_joint: -0.2617742180824279
  pregrasp_joints:
    left_distal_joint: -0.14999999999999997
    left_proximal_joint: -0.29999999999999993
    right_distal_joint: -0.14999999999999997
    right_proximal_joint: -0.29999999999999993
  quality:
    epsilon: 0.0
    volume: 3.979344611067573e-12
    force_closure: false
  energy: 19.512220262265487
  contacts:
  - link: left_distal
    point:
      x: -0.01999999955296516
      "y": -0.025000000372529026
      z: -0.03999999910593032
    normal:
      x: 0.07842145748160845
      "y": 0.9481275429886803
      z: 0.30806531325793357
  - link: right_distal
    point:
      x: -0.018187175635848603
      "y": 0.02500000037252903
      z: 0.0028426027480579485
    normal:
      x: -0.0
      "y": -1.0
      z: -0.0
  planner:
    name: normal
    seed: 5
    restart: 10
- id: 18
  pose:
    position:
      x: 0.036268633767894784
      "y": -0.009096184820747696
      z: -0.0095569221512621
    orientation:
      x: 9.71445146547012e-17
      "y": -0.6724985119639574
      z: 0.21850801222441046
      w: 0.7071067811865476
  joints:
    left_distal_joint: -0.10807783305644986
    left_proximal_joint: -0.2161556661128997
    right_distal_joint: 0.9201965236447243
    right_proximal_joint: -0.2161556661128997
  pregrasp_joints:
    left_distal_joint: -0.14999999999999997
    left_proximal_joint: -0.29999999999999993
    right_distal_joint: -0.14999999999999997
    right_proximal_joint: -0.29999999999999993
  quality:
    epsilon: 0.0
    volume: 3.6082412294734346e-12
    force_closure: false
  energy: 19.636553579058845
  contacts:
  - link: left_distal
    point:
      x: 0.01999999955296516
      "y": 0.025000000372529026
      z: -0.036407379389770324
    normal:
      x: -0.010074063405256295
      "y": -0.9510082552515446
      z: 0.30900131341131787
  - link: right_distal
    point:
      x: 0.011486920785339524
      "y": -0.02500000037252903
      z: 0.011382474513476314
    normal:
      x: -0.0
      "y": 1.0
      z: -0.0
  planner:
    name: normal
    seed: 5
    restart: 9
- id: 19
  pose:
    position:
      x: 0.01548095550224509
      "y": -0.04325929317413563
      z: -0.03613408559758807
    orientation:
      x: 0.5874775383060957
      "y": 0.026174601037100464
      z: 0.019016960807026712
      w: -0.8085934624074216
  joints:
    left_distal_joint: 1.6
    left_proximal_joint: -0.29999660253524774
    right_distal_joint: -0.14999830126762387
    right_proximal_joint: -0.29999660253524774
  pregrasp_joints:
    left_distal_joint: -0.14999999999999997
    left_proximal_joint: -0.29999999999999993
    right_distal_joint: -0.14999999999999997
    right_proximal_joint: -0.29999999999999993
  quality:
    epsilon: 0.0
    volume: 1.8431681458935407e-43
    force_closure: false
  energy: 19.639332480468813
  contacts:
  - link: right_distal
    point:
      x: -0.004484685295783285
      "y": -0.02500000037252903
      z: 0.03999999910593033
    normal:
      x: 0.04669204252725637
      "y": 0.6919265834613494
      z: -0.7204564221825891
  planner:
    name: normal
    seed: 5
    restart: 13
