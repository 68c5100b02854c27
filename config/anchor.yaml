# Template-to-anchor correction (tdrslip_core.planning.anchor), identified by
# `tdrslip anchor identify` (59 plans, 5 s runs, measured
# over the last 1.5 s); regenerate after changing config/robot.yaml or
# config/sim.yaml. Not hand-edited.
format: tdrslip-anchor-1
models:
  '*':
    format: tdrslip-anchor-1
    speed_ratio:
      coef:
      - 0.5366131759531542
      - 9.771938909082454
      - -3.4070487614157914
      residual_sd: 0.1582193559425496
    flight_fraction:
      coef:
      - 0.8628490211088232
      - -2.73637045889604
      - -0.6326739514125165
      residual_sd: 0.07421861939333924
    stance_range_s:
    - 0.03210022702949422
    - 0.09193243279933398
    flight_range_s:
    - 0.05207203304001641
    - 0.29724254248263504
    samples:
    - label: none tau~0 beta 74.0 deg v~ 1.119 T 149 ms
      stance_s: 0.09193243279933398
      flight_s: 0.05657078560019796
      template_speed_mps: 1.2818723625864727
      anchor_speed_mps: 1.5146404875303923
      anchor_flight_fraction: 0.5179229250266313
      fault: null
      setting: none
    - label: none tau~0 beta 76.0 deg v~ 1.323 T 141 ms
      stance_s: 0.08527285924889144
      flight_s: 0.05556081083266039
      template_speed_mps: 1.5329925467208658
      anchor_speed_mps: 1.9315148757610774
      anchor_flight_fraction: 0.5546922477530944
      fault: null
      setting: none
    - label: none tau~0 beta 78.0 deg v~ 1.426 T 199 ms
      stance_s: 0.08280123451631001
      flight_s: 0.1160038791943915
      template_speed_mps: 1.5734674591610263
      anchor_speed_mps: 1.6675044100693865
      anchor_flight_fraction: 0.6162559690331308
      fault: null
      setting: none
    - label: none tau~0 beta 78.0 deg v~ 1.528 T 146 ms
      stance_s: 0.07960825178746493
      flight_s: 0.06616368116402846
      template_speed_mps: 1.771640276631691
      anchor_speed_mps: 1.9463781954420203
      anchor_flight_fraction: 0.5948817129362259
      fault: null
      setting: none
    - label: none tau~0 beta 80.0 deg v~ 1.630 T 187 ms
      stance_s: 0.07843985045107701
      flight_s: 0.10849428188322625
      template_speed_mps: 1.8434990777291322
      anchor_speed_mps: 1.9399489312076628
      anchor_flight_fraction: 0.6410618175433618
      fault: null
      setting: none
    - label: none tau~0 beta 80.0 deg v~ 1.732 T 153 ms
      stance_s: 0.07518450583411983
      flight_s: 0.0777703060751787
      template_speed_mps: 2.0090722204940676
      anchor_speed_mps: 2.390826758949159
      anchor_flight_fraction: 0.6154059609295367
      fault: null
      setting: none
    - label: none tau~0 beta 80.0 deg v~ 1.834 T 132 ms
      stance_s: 0.07186626645992045
      flight_s: 0.059930927737691646
      template_speed_mps: 2.149935252744085
      anchor_speed_mps: 2.1860984287574565
      anchor_flight_fraction: 0.638899160367
      fault: null
      setting: none
    - label: none tau~0 beta 82.0 deg v~ 1.732 T 235 ms
      stance_s: 0.077457076370305
      flight_s: 0.15742479896869974
      template_speed_mps: 1.8842864411561304
      anchor_speed_mps: 1.468711383356463
      anchor_flight_fraction: 0.5422426663263261
      fault: null
      setting: none
    - label: none tau~0 beta 82.0 deg v~ 1.834 T 188 ms
      stance_s: 0.07461379487445884
      flight_s: 0.1135155153140099
      template_speed_mps: 2.0903781918355944
      anchor_speed_mps: 1.8053547706839654
      anchor_flight_fraction: 0.6449152206320694
      fault: null
      setting: none
    - label: none tau~0 beta 82.0 deg v~ 1.936 T 162 ms
      stance_s: 0.07162824475414065
      flight_s: 0.08988166665236601
      template_speed_mps: 2.2458178310992185
      anchor_speed_mps: 1.889802967920873
      anchor_flight_fraction: 0.6445881284828933
      fault: null
      setting: none
    - label: none tau~0 beta 82.0 deg v~ 2.038 T 143 ms
      stance_s: 0.06869224851198649
      flight_s: 0.07427102135635202
      template_speed_mps: 2.385657073545913
      anchor_speed_mps: 2.383446006313025
      anchor_flight_fraction: 0.6566669180002049
      fault: null
      setting: none
    - label: none tau~0 beta 82.0 deg v~ 2.140 T 129 ms
      stance_s: 0.06587466654586446
      flight_s: 0.06312399867242066
      template_speed_mps: 2.5184737686882728
      anchor_speed_mps: 2.3427355519219204
      anchor_flight_fraction: 0.611331158799409
      fault: null
      setting: none
    - label: none tau~0 beta 82.0 deg v~ 2.243 T 118 ms
      stance_s: 0.06320535492433704
      flight_s: 0.05478634676574668
      template_speed_mps: 2.6476069020729076
      anchor_speed_mps: 2.7324745379505115
      anchor_flight_fraction: 0.6609702976597582
      fault: null
      setting: none
    - label: none tau~0 beta 84.0 deg v~ 1.834 T 325 ms
      stance_s: 0.07570054181374627
      flight_s: 0.24927081061439593
      template_speed_mps: 1.7722152114946357
      anchor_speed_mps: 0.9500417136026595
      anchor_flight_fraction: 0.6366487559390033
      fault: null
      setting: none
    - label: none tau~0 beta 84.0 deg v~ 1.936 T 228 ms
      stance_s: 0.07401612980208407
      flight_s: 0.1537892639330357
      template_speed_mps: 2.153146688312573
      anchor_speed_mps: 1.7667032472863997
      anchor_flight_fraction: 0.6321138700231046
      fault: null
      setting: none
    - label: none tau~0 beta 84.0 deg v~ 2.038 T 194 ms
      stance_s: 0.07136220432212101
      flight_s: 0.12250089700804462
      template_speed_mps: 2.3311477812711643
      anchor_speed_mps: 1.8612475008828306
      anchor_flight_fraction: 0.6790520756294848
      fault: null
      setting: none
    - label: none tau~0 beta 84.0 deg v~ 2.140 T 171 ms
      stance_s: 0.0686858458301825
      flight_s: 0.10249165994053823
      template_speed_mps: 2.48190996348496
      anchor_speed_mps: 1.808062786372582
      anchor_flight_fraction: 0.6021817846828402
      fault: null
      setting: none
    - label: none tau~0 beta 84.0 deg v~ 2.243 T 154 ms
      stance_s: 0.06608527625148665
      flight_s: 0.08820675856626023
      template_speed_mps: 2.6212452459966804
      anchor_speed_mps: 1.9377006704117266
      anchor_flight_fraction: 0.6379525837831577
      fault: null
      setting: none
    - label: none tau~0 beta 84.0 deg v~ 2.345 T 141 ms
      stance_s: 0.06359800366233843
      flight_s: 0.0774287165499944
      template_speed_mps: 2.7546571163072344
      anchor_speed_mps: 3.0064894351617935
      anchor_flight_fraction: 0.6150236692308148
      fault: null
      setting: none
    - label: none tau~0 beta 84.0 deg v~ 2.447 T 130 ms
      stance_s: 0.061239038388232324
      flight_s: 0.06900091354802346
      template_speed_mps: 2.884643066606244
      anchor_speed_mps: 2.808546541373212
      anchor_flight_fraction: 0.6115194534591605
      fault: null
      setting: none
    - label: none tau~0 beta 84.0 deg v~ 2.549 T 121 ms
      stance_s: 0.059012263155427895
      flight_s: 0.062235918323320476
      template_speed_mps: 3.0125008932734882
      anchor_speed_mps: 2.9166035460452555
      anchor_flight_fraction: 0.6681770519307145
      fault: null
      setting: none
    - label: none tau~0 beta 84.0 deg v~ 2.651 T 114 ms
      stance_s: 0.05691559545829453
      flight_s: 0.056692393321782324
      template_speed_mps: 3.13896534560094
      anchor_speed_mps: 3.192023964568361
      anchor_flight_fraction: 0.663525361587486
      fault: null
      setting: none
    - label: none tau~0 beta 84.0 deg v~ 2.753 T 107 ms
      stance_s: 0.05494376685790397
      flight_s: 0.05207203304001641
      template_speed_mps: 3.2644786981826113
      anchor_speed_mps: 3.4638579190634338
      anchor_flight_fraction: 0.7569075500102777
      fault: null
      setting: none
    - label: none tau~0 beta 86.0 deg v~ 2.038 T 277 ms
      stance_s: 0.0731477181511521
      flight_s: 0.20345161783337842
      template_speed_mps: 2.1821032391973607
      anchor_speed_mps: 1.4429942913192089
      anchor_flight_fraction: 0.5877079219601263
      fault: null
      setting: none
    - label: none tau~0 beta 86.0 deg v~ 2.140 T 230 ms
      stance_s: 0.07097307505097443
      flight_s: 0.15927084101381014
      template_speed_mps: 2.402036542170797
      anchor_speed_mps: 2.146708774830539
      anchor_flight_fraction: 0.6302567477454959
      fault: null
      setting: none
    - label: none tau~0 beta 86.0 deg v~ 2.243 T 202 ms
      stance_s: 0.06857525619541965
      flight_s: 0.13361618036791173
      template_speed_mps: 2.5689239963461716
      anchor_speed_mps: 1.907403155554029
      anchor_flight_fraction: 0.6265432444496067
      fault: null
      setting: none
    - label: none tau~0 beta 86.0 deg v~ 2.345 T 182 ms
      stance_s: 0.0661878456585495
      flight_s: 0.11569299352151076
      template_speed_mps: 2.7172611034611007
      anchor_speed_mps: 1.1914181608092138
      anchor_flight_fraction: 0.4040708973043382
      fault: null
      setting: none
    - label: none tau~0 beta 86.0 deg v~ 2.447 T 166 ms
      stance_s: 0.06387452545050377
      flight_s: 0.10221893021008337
      template_speed_mps: 2.8564477230940324
      anchor_speed_mps: 2.3568110053817652
      anchor_flight_fraction: 0.6157633696286089
      fault: null
      setting: none
    - label: none tau~0 beta 86.0 deg v~ 2.549 T 153 ms
      stance_s: 0.06166013872792291
      flight_s: 0.09165345460091798
      template_speed_mps: 2.99042285983946
      anchor_speed_mps: 2.177189913490521
      anchor_flight_fraction: 0.6718868156231188
      fault: null
      setting: none
    - label: none tau~0 beta 86.0 deg v~ 2.651 T 143 ms
      stance_s: 0.0595541286015193
      flight_s: 0.08312752147633166
      template_speed_mps: 3.1211694372528163
      anchor_speed_mps: .nan
      anchor_flight_fraction: .nan
      fault: 'fell over: roll -36.6 deg, pitch -60.8 deg (limit 60) at t = 4.100 s'
      setting: none
    - label: none tau~0 beta 86.0 deg v~ 2.753 T 134 ms
      stance_s: 0.05755840050853205
      flight_s: 0.07609785922675126
      template_speed_mps: 3.2497973866916245
      anchor_speed_mps: 3.1212296705226
      anchor_flight_fraction: 0.6613436923881225
      fault: null
      setting: none
    - label: none tau~0 beta 86.0 deg v~ 2.855 T 126 ms
      stance_s: 0.05567086204428928
      flight_s: 0.07020191801044383
      template_speed_mps: 3.376973665109592
      anchor_speed_mps: .nan
      anchor_flight_fraction: .nan
      fault: 'fell over: roll -11.1 deg, pitch -61.0 deg (limit 60) at t = 4.140 s'
      setting: none
    - label: none tau~0 beta 86.0 deg v~ 2.957 T 119 ms
      stance_s: 0.05388728093543755
      flight_s: 0.06518650743906225
      template_speed_mps: 3.503120434765435
      anchor_speed_mps: .nan
      anchor_flight_fraction: .nan
      fault: 'fell over: roll -37.8 deg, pitch -60.7 deg (limit 60) at t = 2.940 s'
      setting: none
    - label: none tau~0 beta 86.0 deg v~ 3.060 T 113 ms
      stance_s: 0.05220233935429069
      flight_s: 0.06086873526955491
      template_speed_mps: 3.6285159703663075
      anchor_speed_mps: .nan
      anchor_flight_fraction: .nan
      fault: 'fell over: roll 43.7 deg, pitch -60.0 deg (limit 60) at t = 3.940 s'
      setting: none
    - label: none tau~0 beta 86.0 deg v~ 3.162 T 108 ms
      stance_s: 0.0506102545946074
      flight_s: 0.05711294667215339
      template_speed_mps: 3.75334986476591
      anchor_speed_mps: 3.6296545307869756
      anchor_flight_fraction: 0.7384977664083217
      fault: null
      setting: none
    - label: none tau~0 beta 86.0 deg v~ 3.264 T 103 ms
      stance_s: 0.04910514724633886
      flight_s: 0.053816331596754724
      template_speed_mps: 3.8777549316279827
      anchor_speed_mps: .nan
      anchor_flight_fraction: .nan
      fault: 'fell over: roll 42.7 deg, pitch -61.2 deg (limit 60) at t = 3.400 s'
      setting: none
    - label: none tau~0 beta 88.0 deg v~ 2.140 T 368 ms
      stance_s: 0.07061044341608724
      flight_s: 0.29724254248263504
      template_speed_mps: 2.051691956070055
      anchor_speed_mps: 0.1829764630899136
      anchor_flight_fraction: 0.19608240438738425
      fault: null
      setting: none
    - label: none tau~0 beta 88.0 deg v~ 2.243 T 273 ms
      stance_s: 0.07029701953140602
      flight_s: 0.20316300872857396
      template_speed_mps: 2.44930581983163
      anchor_speed_mps: 1.5168811079451527
      anchor_flight_fraction: 0.6566770407307204
      fault: null
      setting: none
    - label: none tau~0 beta 88.0 deg v~ 2.345 T 237 ms
      stance_s: 0.06828790406327771
      flight_s: 0.168927280536457
      template_speed_mps: 2.6431470148060936
      anchor_speed_mps: 1.8356730439870739
      anchor_flight_fraction: 0.6453839522060384
      fault: null
      setting: none
    - label: none tau~0 beta 88.0 deg v~ 2.447 T 212 ms
      stance_s: 0.06614534837141818
      flight_s: 0.14631706196269584
      template_speed_mps: 2.8045754845707678
      anchor_speed_mps: 1.7853688474766773
      anchor_flight_fraction: 0.5626992941582472
      fault: null
      setting: none
    - label: none tau~0 beta 88.0 deg v~ 2.549 T 194 ms
      stance_s: 0.0640164949030604
      flight_s: 0.12963082806682555
      template_speed_mps: 2.951707667825299
      anchor_speed_mps: 1.7385555879719403
      anchor_flight_fraction: 0.6171964468933577
      fault: null
      setting: none
    - label: none tau~0 beta 88.0 deg v~ 2.651 T 179 ms
      stance_s: 0.061950166521247914
      flight_s: 0.11662545065613857
      template_speed_mps: 3.0910350089181553
      anchor_speed_mps: 2.2843905059036453
      anchor_flight_fraction: 0.6232932223682927
      fault: null
      setting: none
    - label: none tau~0 beta 88.0 deg v~ 2.753 T 166 ms
      stance_s: 0.059966164639177824
      flight_s: 0.10613876520696604
      template_speed_mps: 3.2256136817734875
      anchor_speed_mps: 1.3951597308228993
      anchor_flight_fraction: 0.5902503749836824
      fault: null
      setting: none
    - label: none tau~0 beta 88.0 deg v~ 2.855 T 156 ms
      stance_s: 0.05807218376103854
      flight_s: 0.09747801183187806
      template_speed_mps: 3.3570992488016262
      anchor_speed_mps: 2.0104225458456093
      anchor_flight_fraction: 0.5738386256683543
      fault: null
      setting: none
    - label: none tau~0 beta 88.0 deg v~ 2.957 T 146 ms
      stance_s: 0.05626996869012937
      flight_s: 0.09019356065316363
      template_speed_mps: 3.486470516104397
      anchor_speed_mps: 2.2485822461545224
      anchor_flight_fraction: 0.5630364209103857
      fault: null
      setting: none
    - label: none tau~0 beta 88.0 deg v~ 3.060 T 139 ms
      stance_s: 0.05455810992155742
      flight_s: 0.0839764749109864
      template_speed_mps: 3.6143424349622246
      anchor_speed_mps: .nan
      anchor_flight_fraction: .nan
      fault: 'fell over: roll 17.0 deg, pitch -60.4 deg (limit 60) at t = 4.810 s'
      setting: none
    - label: none tau~0 beta 88.0 deg v~ 3.162 T 132 ms
      stance_s: 0.05293349289454802
      flight_s: 0.07860563068092138
      template_speed_mps: 3.74111930595017
      anchor_speed_mps: .nan
      anchor_flight_fraction: .nan
      fault: 'fell over: roll 37.4 deg, pitch -61.8 deg (limit 60) at t = 4.640 s'
      setting: none
    - label: none tau~0 beta 88.0 deg v~ 3.264 T 125 ms
      stance_s: 0.05139211160422321
      flight_s: 0.07391778403075144
      template_speed_mps: 3.86707660630801
      anchor_speed_mps: 2.019906883916894
      anchor_flight_fraction: 0.5591791180684632
      fault: null
      setting: none
    - label: none tau~0 beta 88.0 deg v~ 3.366 T 120 ms
      stance_s: 0.049929546353202126
      flight_s: 0.06978944046069478
      template_speed_mps: 3.99240760123047
      anchor_speed_mps: .nan
      anchor_flight_fraction: .nan
      fault: 'fell over: roll -24.7 deg, pitch -61.3 deg (limit 60) at t = 3.330 s'
      setting: none
    - label: none tau~0 beta 88.0 deg v~ 3.468 T 115 ms
      stance_s: 0.04854125028801474
      flight_s: 0.06612529312652497
      template_speed_mps: 4.117251252132276
      anchor_speed_mps: .nan
      anchor_flight_fraction: .nan
      fault: 'fell over: roll -4.3 deg, pitch -60.8 deg (limit 60) at t = 4.250 s'
      setting: none
    - label: none tau~0 beta 88.0 deg v~ 3.570 T 110 ms
      stance_s: 0.04722272165212475
      flight_s: 0.06285054687823523
      template_speed_mps: 4.24170960835117
      anchor_speed_mps: 2.518108167181827
      anchor_flight_fraction: 0.7019199368677941
      fault: null
      setting: none
    - label: 500k tau~0.5 beta 86.0 deg v~ 2.125 T 117 ms
      stance_s: 0.04592813087353392
      flight_s: 0.07068288456179589
      template_speed_mps: 2.4783226536368126
      anchor_speed_mps: 2.54344476653989
      anchor_flight_fraction: 0.6993666532581425
      fault: null
      setting: 500k
    - label: 500k tau~0.5 beta 88.0 deg v~ 1.029 T 156 ms
      stance_s: 0.08355501957250477
      flight_s: 0.07259600627339756
      template_speed_mps: 1.0419444575217542
      anchor_speed_mps: 0.9387320274254728
      anchor_flight_fraction: 0.5293975583102952
      fault: null
      setting: 500k
    - label: 500k tau~0.7 beta 88.0 deg v~ 3.074 T 105 ms
      stance_s: 0.03210022702949422
      flight_s: 0.07247219690039455
      template_speed_mps: 3.632101258817234
      anchor_speed_mps: 1.1391059557268712
      anchor_flight_fraction: 0.8057834099852458
      fault: null
      setting: 500k
    - label: 1M tau~0.5 beta 86.0 deg v~ 1.344 T 127 ms
      stance_s: 0.06583674833572069
      flight_s: 0.06108117447373451
      template_speed_mps: 1.486700274330746
      anchor_speed_mps: 1.5207287034387829
      anchor_flight_fraction: 0.604926308936027
      fault: null
      setting: 1M
    - label: 1M tau~0.5 beta 88.0 deg v~ 1.277 T 138 ms
      stance_s: 0.07913170322512593
      flight_s: 0.05922658313246999
      template_speed_mps: 1.3642349305607229
      anchor_speed_mps: 1.25564568234734
      anchor_flight_fraction: 0.5798310461798999
      fault: null
      setting: 1M
    - label: 1M tau~0.7 beta 86.0 deg v~ 1.951 T 111 ms
      stance_s: 0.03992459759798653
      flight_s: 0.07102475566241362
      template_speed_mps: 2.263096304851821
      anchor_speed_mps: 2.143924602498086
      anchor_flight_fraction: 0.7107093653883801
      fault: null
      setting: 1M
    - label: 1M tau~0.7 beta 88.0 deg v~ 1.571 T 129 ms
      stance_s: 0.05086369801412323
      flight_s: 0.07776368591331145
      template_speed_mps: 1.7690474964702363
      anchor_speed_mps: 1.8597156427935209
      anchor_flight_fraction: 0.6726597472785368
      fault: null
      setting: 1M
    - label: 1M tau~0.9 beta 88.0 deg v~ 2.179 T 118 ms
      stance_s: 0.03527143081261597
      flight_s: 0.0825413990130096
      template_speed_mps: 2.533971473916409
      anchor_speed_mps: .nan
      anchor_flight_fraction: .nan
      fault: 'fell over: roll -2.4 deg, pitch -61.9 deg (limit 60) at t = 3.750 s'
      setting: 1M
  1M:
    format: tdrslip-anchor-1
    speed_ratio:
      coef:
      - 0.9854713024121727
      - 0.0
      - 0.0
      residual_sd: 0.061684746510379466
    flight_fraction:
      coef:
      - 0.642031616945711
      - 0.0
      - 0.0
      residual_sd: 0.060278327738708073
    stance_range_s:
    - 0.03992459759798653
    - 0.07913170322512593
    flight_range_s:
    - 0.05922658313246999
    - 0.07776368591331145
    samples:
    - label: 1M tau~0.5 beta 86.0 deg v~ 1.344 T 127 ms
      stance_s: 0.06583674833572069
      flight_s: 0.06108117447373451
      template_speed_mps: 1.486700274330746
      anchor_speed_mps: 1.5207287034387829
      anchor_flight_fraction: 0.604926308936027
      fault: null
      setting: 1M
    - label: 1M tau~0.5 beta 88.0 deg v~ 1.277 T 138 ms
      stance_s: 0.07913170322512593
      flight_s: 0.05922658313246999
      template_speed_mps: 1.3642349305607229
      anchor_speed_mps: 1.25564568234734
      anchor_flight_fraction: 0.5798310461798999
      fault: null
      setting: 1M
    - label: 1M tau~0.7 beta 86.0 deg v~ 1.951 T 111 ms
      stance_s: 0.03992459759798653
      flight_s: 0.07102475566241362
      template_speed_mps: 2.263096304851821
      anchor_speed_mps: 2.143924602498086
      anchor_flight_fraction: 0.7107093653883801
      fault: null
      setting: 1M
    - label: 1M tau~0.7 beta 88.0 deg v~ 1.571 T 129 ms
      stance_s: 0.05086369801412323
      flight_s: 0.07776368591331145
      template_speed_mps: 1.7690474964702363
      anchor_speed_mps: 1.8597156427935209
      anchor_flight_fraction: 0.6726597472785368
      fault: null
      setting: 1M
    - label: 1M tau~0.9 beta 88.0 deg v~ 2.179 T 118 ms
      stance_s: 0.03527143081261597
      flight_s: 0.0825413990130096
      template_speed_mps: 2.533971473916409
      anchor_speed_mps: .nan
      anchor_flight_fraction: .nan
      fault: 'fell over: roll -2.4 deg, pitch -61.9 deg (limit 60) at t = 3.750 s'
      setting: 1M
  500k:
    format: tdrslip-anchor-1
    speed_ratio:
      coef:
      - 0.7469469743876053
      - 0.0
      - 0.0
      residual_sd: 0.38046711791093063
    flight_fraction:
      coef:
      - 0.6781825405178945
      - 0.0
      - 0.0
      residual_sd: 0.13940537911417047
    stance_range_s:
    - 0.03210022702949422
    - 0.08355501957250477
    flight_range_s:
    - 0.07068288456179589
    - 0.07259600627339756
    samples:
    - label: 500k tau~0.5 beta 86.0 deg v~ 2.125 T 117 ms
      stance_s: 0.04592813087353392
      flight_s: 0.07068288456179589
      template_speed_mps: 2.4783226536368126
      anchor_speed_mps: 2.54344476653989
      anchor_flight_fraction: 0.6993666532581425
      fault: null
      setting: 500k
    - label: 500k tau~0.5 beta 88.0 deg v~ 1.029 T 156 ms
      stance_s: 0.08355501957250477
      flight_s: 0.07259600627339756
      template_speed_mps: 1.0419444575217542
      anchor_speed_mps: 0.9387320274254728
      anchor_flight_fraction: 0.5293975583102952
      fault: null
      setting: 500k
    - label: 500k tau~0.7 beta 88.0 deg v~ 3.074 T 105 ms
      stance_s: 0.03210022702949422
      flight_s: 0.07247219690039455
      template_speed_mps: 3.632101258817234
      anchor_speed_mps: 1.1391059557268712
      anchor_flight_fraction: 0.8057834099852458
      fault: null
      setting: 500k
  none:
    format: tdrslip-anchor-1
    speed_ratio:
      coef:
      - 0.2902496749593917
      - 13.595966673561511
      - -3.549845787058016
      residual_sd: 0.13479969964531766
    flight_fraction:
      coef:
      - 0.7890089538361109
      - -1.498227367746789
      - -0.7101428966514824
      residual_sd: 0.07783889336891546
    stance_range_s:
    - 0.04722272165212475
    - 0.09193243279933398
    flight_range_s:
    - 0.05207203304001641
    - 0.29724254248263504
    samples:
    - label: none tau~0 beta 74.0 deg v~ 1.119 T 149 ms
      stance_s: 0.09193243279933398
      flight_s: 0.05657078560019796
      template_speed_mps: 1.2818723625864727
      anchor_speed_mps: 1.5146404875303923
      anchor_flight_fraction: 0.5179229250266313
      fault: null
      setting: none
    - label: none tau~0 beta 76.0 deg v~ 1.323 T 141 ms
      stance_s: 0.08527285924889144
      flight_s: 0.05556081083266039
      template_speed_mps: 1.5329925467208658
      anchor_speed_mps: 1.9315148757610774
      anchor_flight_fraction: 0.5546922477530944
      fault: null
      setting: none
    - label: none tau~0 beta 78.0 deg v~ 1.426 T 199 ms
      stance_s: 0.08280123451631001
      flight_s: 0.1160038791943915
      template_speed_mps: 1.5734674591610263
      anchor_speed_mps: 1.6675044100693865
      anchor_flight_fraction: 0.6162559690331308
      fault: null
      setting: none
    - label: none tau~0 beta 78.0 deg v~ 1.528 T 146 ms
      stance_s: 0.07960825178746493
      flight_s: 0.06616368116402846
      template_speed_mps: 1.771640276631691
      anchor_speed_mps: 1.9463781954420203
      anchor_flight_fraction: 0.5948817129362259
      fault: null
      setting: none
    - label: none tau~0 beta 80.0 deg v~ 1.630 T 187 ms
      stance_s: 0.07843985045107701
      flight_s: 0.10849428188322625
      template_speed_mps: 1.8434990777291322
      anchor_speed_mps: 1.9399489312076628
      anchor_flight_fraction: 0.6410618175433618
      fault: null
      setting: none
    - label: none tau~0 beta 80.0 deg v~ 1.732 T 153 ms
      stance_s: 0.07518450583411983
      flight_s: 0.0777703060751787
      template_speed_mps: 2.0090722204940676
      anchor_speed_mps: 2.390826758949159
      anchor_flight_fraction: 0.6154059609295367
      fault: null
      setting: none
    - label: none tau~0 beta 80.0 deg v~ 1.834 T 132 ms
      stance_s: 0.07186626645992045
      flight_s: 0.059930927737691646
      template_speed_mps: 2.149935252744085
      anchor_speed_mps: 2.1860984287574565
      anchor_flight_fraction: 0.638899160367
      fault: null
      setting: none
    - label: none tau~0 beta 82.0 deg v~ 1.732 T 235 ms
      stance_s: 0.077457076370305
      flight_s: 0.15742479896869974
      template_speed_mps: 1.8842864411561304
      anchor_speed_mps: 1.468711383356463
      anchor_flight_fraction: 0.5422426663263261
      fault: null
      setting: none
    - label: none tau~0 beta 82.0 deg v~ 1.834 T 188 ms
      stance_s: 0.07461379487445884
      flight_s: 0.1135155153140099
      template_speed_mps: 2.0903781918355944
      anchor_speed_mps: 1.8053547706839654
      anchor_flight_fraction: 0.6449152206320694
      fault: null
      setting: none
    - label: none tau~0 beta 82.0 deg v~ 1.936 T 162 ms
      stance_s: 0.07162824475414065
      flight_s: 0.08988166665236601
      template_speed_mps: 2.2458178310992185
      anchor_speed_mps: 1.889802967920873
      anchor_flight_fraction: 0.6445881284828933
      fault: null
      setting: none
    - label: none tau~0 beta 82.0 deg v~ 2.038 T 143 ms
      stance_s: 0.06869224851198649
      flight_s: 0.07427102135635202
      template_speed_mps: 2.385657073545913
      anchor_speed_mps: 2.383446006313025
      anchor_flight_fraction: 0.6566669180002049
      fault: null
      setting: none
    - label: none tau~0 beta 82.0 deg v~ 2.140 T 129 ms
      stance_s: 0.06587466654586446
      flight_s: 0.06312399867242066
      template_speed_mps: 2.5184737686882728
      anchor_speed_mps: 2.3427355519219204
      anchor_flight_fraction: 0.611331158799409
      fault: null
      setting: none
    - label: none tau~0 beta 82.0 deg v~ 2.243 T 118 ms
      stance_s: 0.06320535492433704
      flight_s: 0.05478634676574668
      template_speed_mps: 2.6476069020729076
      anchor_speed_mps: 2.7324745379505115
      anchor_flight_fraction: 0.6609702976597582
      fault: null
      setting: none
    - label: none tau~0 beta 84.0 deg v~ 1.834 T 325 ms
      stance_s: 0.07570054181374627
      flight_s: 0.24927081061439593
      template_speed_mps: 1.7722152114946357
      anchor_speed_mps: 0.9500417136026595
      anchor_flight_fraction: 0.6366487559390033
      fault: null
      setting: none
    - label: none tau~0 beta 84.0 deg v~ 1.936 T 228 ms
      stance_s: 0.07401612980208407
      flight_s: 0.1537892639330357
      template_speed_mps: 2.153146688312573
      anchor_speed_mps: 1.7667032472863997
      anchor_flight_fraction: 0.6321138700231046
      fault: null
      setting: none
    - label: none tau~0 beta 84.0 deg v~ 2.038 T 194 ms
      stance_s: 0.07136220432212101
      flight_s: 0.12250089700804462
      template_speed_mps: 2.3311477812711643
      anchor_speed_mps: 1.8612475008828306
      anchor_flight_fraction: 0.6790520756294848
      fault: null
      setting: none
    - label: none tau~0 beta 84.0 deg v~ 2.140 T 171 ms
      stance_s: 0.0686858458301825
      flight_s: 0.10249165994053823
      template_speed_mps: 2.48190996348496
      anchor_speed_mps: 1.808062786372582
      anchor_flight_fraction: 0.6021817846828402
      fault: null
      setting: none
    - label: none tau~0 beta 84.0 deg v~ 2.243 T 154 ms
      stance_s: 0.06608527625148665
      flight_s: 0.08820675856626023
      template_speed_mps: 2.6212452459966804
      anchor_speed_mps: 1.9377006704117266
      anchor_flight_fraction: 0.6379525837831577
      fault: null
      setting: none
    - label: none tau~0 beta 84.0 deg v~ 2.345 T 141 ms
      stance_s: 0.06359800366233843
      flight_s: 0.0774287165499944
      template_speed_mps: 2.7546571163072344
      anchor_speed_mps: 3.0064894351617935
      anchor_flight_fraction: 0.6150236692308148
      fault: null
      setting: none
    - label: none tau~0 beta 84.0 deg v~ 2.447 T 130 ms
      stance_s: 0.061239038388232324
      flight_s: 0.06900091354802346
      template_speed_mps: 2.884643066606244
      anchor_speed_mps: 2.808546541373212
      anchor_flight_fraction: 0.6115194534591605
      fault: null
      setting: none
    - label: none tau~0 beta 84.0 deg v~ 2.549 T 121 ms
      stance_s: 0.059012263155427895
      flight_s: 0.062235918323320476
      template_speed_mps: 3.0125008932734882
      anchor_speed_mps: 2.9166035460452555
      anchor_flight_fraction: 0.6681770519307145
      fault: null
      setting: none
    - label: none tau~0 beta 84.0 deg v~ 2.651 T 114 ms
      stance_s: 0.05691559545829453
      flight_s: 0.056692393321782324
      template_speed_mps: 3.13896534560094
      anchor_speed_mps: 3.192023964568361
      anchor_flight_fraction: 0.663525361587486
      fault: null
      setting: none
    - label: none tau~0 beta 84.0 deg v~ 2.753 T 107 ms
      stance_s: 0.05494376685790397
      flight_s: 0.05207203304001641
      template_speed_mps: 3.2644786981826113
      anchor_speed_mps: 3.4638579190634338
      anchor_flight_fraction: 0.7569075500102777
      fault: null
      setting: none
    - label: none tau~0 beta 86.0 deg v~ 2.038 T 277 ms
      stance_s: 0.0731477181511521
      flight_s: 0.20345161783337842
      template_speed_mps: 2.1821032391973607
      anchor_speed_mps: 1.4429942913192089
      anchor_flight_fraction: 0.5877079219601263
      fault: null
      setting: none
    - label: none tau~0 beta 86.0 deg v~ 2.140 T 230 ms
      stance_s: 0.07097307505097443
      flight_s: 0.15927084101381014
      template_speed_mps: 2.402036542170797
      anchor_speed_mps: 2.146708774830539
      anchor_flight_fraction: 0.6302567477454959
      fault: null
      setting: none
    - label: none tau~0 beta 86.0 deg v~ 2.243 T 202 ms
      stance_s: 0.06857525619541965
      flight_s: 0.13361618036791173
      template_speed_mps: 2.5689239963461716
      anchor_speed_mps: 1.907403155554029
      anchor_flight_fraction: 0.6265432444496067
      fault: null
      setting: none
    - label: none tau~0 beta 86.0 deg v~ 2.345 T 182 ms
      stance_s: 0.0661878456585495
      flight_s: 0.11569299352151076
      template_speed_mps: 2.7172611034611007
      anchor_speed_mps: 1.1914181608092138
      anchor_flight_fraction: 0.4040708973043382
      fault: null
      setting: none
    - label: none tau~0 beta 86.0 deg v~ 2.447 T 166 ms
      stance_s: 0.06387452545050377
      flight_s: 0.10221893021008337
      template_speed_mps: 2.8564477230940324
      anchor_speed_mps: 2.3568110053817652
      anchor_flight_fraction: 0.6157633696286089
      fault: null
      setting: none
    - label: none tau~0 beta 86.0 deg v~ 2.549 T 153 ms
      stance_s: 0.06166013872792291
      flight_s: 0.09165345460091798
      template_speed_mps: 2.99042285983946
      anchor_speed_mps: 2.177189913490521
      anchor_flight_fraction: 0.6718868156231188
      fault: null
      setting: none
    - label: none tau~0 beta 86.0 deg v~ 2.651 T 143 ms
      stance_s: 0.0595541286015193
      flight_s: 0.08312752147633166
      template_speed_mps: 3.1211694372528163
      anchor_speed_mps: .nan
      anchor_flight_fraction: .nan
      fault: 'fell over: roll -36.6 deg, pitch -60.8 deg (limit 60) at t = 4.100 s'
      setting: none
    - label: none tau~0 beta 86.0 deg v~ 2.753 T 134 ms
      stance_s: 0.05755840050853205
      flight_s: 0.07609785922675126
      template_speed_mps: 3.2497973866916245
      anchor_speed_mps: 3.1212296705226
      anchor_flight_fraction: 0.6613436923881225
      fault: null
      setting: none
    - label: none tau~0 beta 86.0 deg v~ 2.855 T 126 ms
      stance_s: 0.05567086204428928
      flight_s: 0.07020191801044383
      template_speed_mps: 3.376973665109592
      anchor_speed_mps: .nan
      anchor_flight_fraction: .nan
      fault: 'fell over: roll -11.1 deg, pitch -61.0 deg (limit 60) at t = 4.140 s'
      setting: none
    - label: none tau~0 beta 86.0 deg v~ 2.957 T 119 ms
      stance_s: 0.05388728093543755
      flight_s: 0.06518650743906225
      template_speed_mps: 3.503120434765435
      anchor_speed_mps: .nan
      anchor_flight_fraction: .nan
      fault: 'fell over: roll -37.8 deg, pitch -60.7 deg (limit 60) at t = 2.940 s'
      setting: none
    - label: none tau~0 beta 86.0 deg v~ 3.060 T 113 ms
      stance_s: 0.05220233935429069
      flight_s: 0.06086873526955491
      template_speed_mps: 3.6285159703663075
      anchor_speed_mps: .nan
      anchor_flight_fraction: .nan
      fault: 'fell over: roll 43.7 deg, pitch -60.0 deg (limit 60) at t = 3.940 s'
      setting: none
    - label: none tau~0 beta 86.0 deg v~ 3.162 T 108 ms
      stance_s: 0.0506102545946074
      flight_s: 0.05711294667215339
      template_speed_mps: 3.75334986476591
      anchor_speed_mps: 3.6296545307869756
      anchor_flight_fraction: 0.7384977664083217
      fault: null
      setting: none
    - label: none tau~0 beta 86.0 deg v~ 3.264 T 103 ms
      stance_s: 0.04910514724633886
      flight_s: 0.053816331596754724
      template_speed_mps: 3.8777549316279827
      anchor_speed_mps: .nan
      anchor_flight_fraction: .nan
      fault: 'fell over: roll 42.7 deg, pitch -61.2 deg (limit 60) at t = 3.400 s'
      setting: none
    - label: none tau~0 beta 88.0 deg v~ 2.140 T 368 ms
      stance_s: 0.07061044341608724
      flight_s: 0.29724254248263504
      template_speed_mps: 2.051691956070055
      anchor_speed_mps: 0.1829764630899136
      anchor_flight_fraction: 0.19608240438738425
      fault: null
      setting: none
    - label: none tau~0 beta 88.0 deg v~ 2.243 T 273 ms
      stance_s: 0.07029701953140602
      flight_s: 0.20316300872857396
      template_speed_mps: 2.44930581983163
      anchor_speed_mps: 1.5168811079451527
      anchor_flight_fraction: 0.6566770407307204
      fault: null
      setting: none
    - label: none tau~0 beta 88.0 deg v~ 2.345 T 237 ms
      stance_s: 0.06828790406327771
      flight_s: 0.168927280536457
      template_speed_mps: 2.6431470148060936
      anchor_speed_mps: 1.8356730439870739
      anchor_flight_fraction: 0.6453839522060384
      fault: null
      setting: none
    - label: none tau~0 beta 88.0 deg v~ 2.447 T 212 ms
      stance_s: 0.06614534837141818
      flight_s: 0.14631706196269584
      template_speed_mps: 2.8045754845707678
      anchor_speed_mps: 1.7853688474766773
      anchor_flight_fraction: 0.5626992941582472
      fault: null
      setting: none
    - label: none tau~0 beta 88.0 deg v~ 2.549 T 194 ms
      stance_s: 0.0640164949030604
      flight_s: 0.12963082806682555
      template_speed_mps: 2.951707667825299
      anchor_speed_mps: 1.7385555879719403
      anchor_flight_fraction: 0.6171964468933577
      fault: null
      setting: none
    - label: none tau~0 beta 88.0 deg v~ 2.651 T 179 ms
      stance_s: 0.061950166521247914
      flight_s: 0.11662545065613857
      template_speed_mps: 3.0910350089181553
      anchor_speed_mps: 2.2843905059036453
      anchor_flight_fraction: 0.6232932223682927
      fault: null
      setting: none
    - label: none tau~0 beta 88.0 deg v~ 2.753 T 166 ms
      stance_s: 0.059966164639177824
      flight_s: 0.10613876520696604
      template_speed_mps: 3.2256136817734875
      anchor_speed_mps: 1.3951597308228993
      anchor_flight_fraction: 0.5902503749836824
      fault: null
      setting: none
    - label: none tau~0 beta 88.0 deg v~ 2.855 T 156 ms
      stance_s: 0.05807218376103854
      flight_s: 0.09747801183187806
      template_speed_mps: 3.3570992488016262
      anchor_speed_mps: 2.0104225458456093
      anchor_flight_fraction: 0.5738386256683543
      fault: null
      setting: none
    - label: none tau~0 beta 88.0 deg v~ 2.957 T 146 ms
      stance_s: 0.05626996869012937
      flight_s: 0.09019356065316363
      template_speed_mps: 3.486470516104397
      anchor_speed_mps: 2.2485822461545224
      anchor_flight_fraction: 0.5630364209103857
      fault: null
      setting: none
    - label: none tau~0 beta 88.0 deg v~ 3.060 T 139 ms
      stance_s: 0.05455810992155742
      flight_s: 0.0839764749109864
      template_speed_mps: 3.6143424349622246
      anchor_speed_mps: .nan
      anchor_flight_fraction: .nan
      fault: 'fell over: roll 17.0 deg, pitch -60.4 deg (limit 60) at t = 4.810 s'
      setting: none
    - label: none tau~0 beta 88.0 deg v~ 3.162 T 132 ms
      stance_s: 0.05293349289454802
      flight_s: 0.07860563068092138
      template_speed_mps: 3.74111930595017
      anchor_speed_mps: .nan
      anchor_flight_fraction: .nan
      fault: 'fell over: roll 37.4 deg, pitch -61.8 deg (limit 60) at t = 4.640 s'
      setting: none
    - label: none tau~0 beta 88.0 deg v~ 3.264 T 125 ms
      stance_s: 0.05139211160422321
      flight_s: 0.07391778403075144
      template_speed_mps: 3.86707660630801
      anchor_speed_mps: 2.019906883916894
      anchor_flight_fraction: 0.5591791180684632
      fault: null
      setting: none
    - label: none tau~0 beta 88.0 deg v~ 3.366 T 120 ms
      stance_s: 0.049929546353202126
      flight_s: 0.06978944046069478
      template_speed_mps: 3.99240760123047
      anchor_speed_mps: .nan
      anchor_flight_fraction: .nan
      fault: 'fell over: roll -24.7 deg, pitch -61.3 deg (limit 60) at t = 3.330 s'
      setting: none
    - label: none tau~0 beta 88.0 deg v~ 3.468 T 115 ms
      stance_s: 0.04854125028801474
      flight_s: 0.06612529312652497
      template_speed_mps: 4.117251252132276
      anchor_speed_mps: .nan
      anchor_flight_fraction: .nan
      fault: 'fell over: roll -4.3 deg, pitch -60.8 deg (limit 60) at t = 4.250 s'
      setting: none
    - label: none tau~0 beta 88.0 deg v~ 3.570 T 110 ms
      stance_s: 0.04722272165212475
      flight_s: 0.06285054687823523
      template_speed_mps: 4.24170960835117
      anchor_speed_mps: 2.518108167181827
      anchor_flight_fraction: 0.7019199368677941
      fault: null
      setting: none
