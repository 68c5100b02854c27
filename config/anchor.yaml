# Template-to-anchor correction (tdrslip_core.planning.anchor), identified by
# `tdrslip anchor identify` (110 plans x 2 seeds, 5 s runs,
# measured across x = 1.7-3.31 m as config/experiments/tdr_1m_2p0mps.yaml);
# regenerate after changing config/robot.yaml, config/sim.yaml or the experiment file.
# Not hand-edited.
format: tdrslip-anchor-1
models:
  '*':
    format: tdrslip-anchor-1
    speed_ratio:
      features:
      - T_s
      - T_f
      - v
      - beta
      - tau
      coef:
      - 2.6492073179094655
      - -7.430105124743298
      - -2.497186565586608
      - -0.2192512823928701
      - -0.00557355698067977
      - -0.19308844681002515
      residual_sd: 0.08644792249968733
      cov:
      - - 23.12001139130799
        - -42.67298223530935
        - 10.772765562722386
        - -1.574830806984991
        - -0.22271700401357267
        - 1.1054793486637742
      - - -42.672982235325925
        - 847.314912158673
        - 3.2822286144407498
        - 18.653228738470116
        - -0.717821678779688
        - 39.388059614044835
      - - 10.77276556272248
        - 3.2822286144483885
        - 12.349868739224092
        - -0.45506375358033446
        - -0.14310064956123225
        - 2.191882722263062
      - - -1.574830806985355
        - 18.65322873846956
        - -0.4550637535805028
        - 0.5022338395345518
        - -0.009328161031245974
        - 0.7838684575540261
      - - -0.22271700401354871
        - -0.7178216787798897
        - -0.14310064956122004
        - -0.009328161031251208
        - 0.003845065709999822
        - -0.07266070604830789
      - - 1.1054793486629257
        - 39.38805961404717
        - 2.1918827222626565
        - 0.7838684575541064
        - -0.07266070604830095
        - 2.3741951428040147
      loo_sd:
        ? ''
        : 0.13936678535077024
        T_s+T_f: 0.08969563202607389
        T_s+T_f+v: 0.08964123634090326
        T_s+T_f+v+beta+tau: 0.0882004239973338
    flight_fraction:
      coef:
      - 0.7878339936206089
      - -2.424650443748157
      - -0.020157945025954846
      residual_sd: 0.03903136954690146
    stance_range_s:
    - 0.04191362275373637
    - 0.08574538365866781
    flight_range_s:
    - 0.05523473191479683
    - 0.2229382167282362
    samples:
    - label: none v 1.5 tau~0.000 beta 76.00 deg v~ 1.305 T 151 ms p 4 seed 101
      stance_s: 0.08574538365866781
      flight_s: 0.06565719614995948
      template_speed_mps: 1.4999999999974045
      anchor_speed_mps: 1.3088841075186495
      anchor_flight_fraction: 0.5710592606586997
      fault: null
      setting: none
      beta_deg: 76.0
      tau: 0.0
    - label: none v 1.5 tau~0.000 beta 76.00 deg v~ 1.305 T 151 ms p 4 seed 102
      stance_s: 0.08574538365866781
      flight_s: 0.06565719614995948
      template_speed_mps: 1.4999999999974045
      anchor_speed_mps: 1.224684241684561
      anchor_flight_fraction: 0.5298747901257388
      fault: null
      setting: none
      beta_deg: 76.0
      tau: 0.0
    - label: none v 1.5 tau~0.000 beta 77.00 deg v~ 1.350 T 188 ms p 4 seed 101
      stance_s: 0.08443314665461198
      flight_s: 0.10391002366028479
      template_speed_mps: 1.500000000000002
      anchor_speed_mps: 1.6419995982161644
      anchor_flight_fraction: 0.548484647815553
      fault: null
      setting: none
      beta_deg: 77.0
      tau: 0.0
    - label: none v 1.5 tau~0.000 beta 77.00 deg v~ 1.350 T 188 ms p 4 seed 102
      stance_s: 0.08443314665461198
      flight_s: 0.10391002366028479
      template_speed_mps: 1.500000000000002
      anchor_speed_mps: 1.791681788857278
      anchor_flight_fraction: 0.5612052359494789
      fault: null
      setting: none
      beta_deg: 77.0
      tau: 0.0
    - label: none v 1.5 tau~0.000 beta 78.00 deg v~ 1.407 T 223 ms p 2 seed 101
      stance_s: 0.08320666689950737
      flight_s: 0.13946385654026003
      template_speed_mps: 1.4999999999996432
      anchor_speed_mps: 1.3711220264401929
      anchor_flight_fraction: 0.6281998682890276
      fault: null
      setting: none
      beta_deg: 78.0
      tau: 0.0
    - label: none v 1.5 tau~0.000 beta 78.00 deg v~ 1.407 T 223 ms p 2 seed 102
      stance_s: 0.08320666689950737
      flight_s: 0.13946385654026003
      template_speed_mps: 1.4999999999996432
      anchor_speed_mps: 1.3846096488474782
      anchor_flight_fraction: 0.6005705078067066
      fault: null
      setting: none
      beta_deg: 78.0
      tau: 0.0
    - label: none v 1.6 tau~0.000 beta 77.00 deg v~ 1.395 T 157 ms p 4 seed 101
      stance_s: 0.08325748266609838
      flight_s: 0.07377469851044527
      template_speed_mps: 1.5999999999987804
      anchor_speed_mps: 1.6853050727784642
      anchor_flight_fraction: 0.6153101354467276
      fault: null
      setting: none
      beta_deg: 77.0
      tau: 0.0
    - label: none v 1.6 tau~0.000 beta 77.00 deg v~ 1.395 T 157 ms p 4 seed 102
      stance_s: 0.08325748266609838
      flight_s: 0.07377469851044527
      template_speed_mps: 1.5999999999987804
      anchor_speed_mps: 1.7014862450905193
      anchor_flight_fraction: 0.6178200132367394
      fault: null
      setting: none
      beta_deg: 77.0
      tau: 0.0
    - label: none v 1.6 tau~0.000 beta 78.00 deg v~ 1.435 T 191 ms p 4 seed 101
      stance_s: 0.08254854024073709
      flight_s: 0.10807467028609039
      template_speed_mps: 1.5999999999999983
      anchor_speed_mps: 1.6300407913091377
      anchor_flight_fraction: 0.6153065958742993
      fault: null
      setting: none
      beta_deg: 78.0
      tau: 0.0
    - label: none v 1.6 tau~0.000 beta 78.00 deg v~ 1.435 T 191 ms p 4 seed 102
      stance_s: 0.08254854024073709
      flight_s: 0.10807467028609039
      template_speed_mps: 1.5999999999999983
      anchor_speed_mps: 1.5578954646772225
      anchor_flight_fraction: 0.6421240490176358
      fault: null
      setting: none
      beta_deg: 78.0
      tau: 0.0
    - label: none v 1.9 tau~0.000 beta 79.00 deg v~ 1.636 T 147 ms p 4 seed 101
      stance_s: 0.07704689070225632
      flight_s: 0.07030924556468296
      template_speed_mps: 1.899999999999529
      anchor_speed_mps: .nan
      anchor_flight_fraction: .nan
      fault: 'fell over: roll -26.1 deg, pitch -60.9 deg (limit 60) at t = 2.420 s'
      setting: none
      beta_deg: 79.0
      tau: 0.0
    - label: none v 1.9 tau~0.000 beta 79.00 deg v~ 1.636 T 147 ms p 4 seed 102
      stance_s: 0.07704689070225632
      flight_s: 0.07030924556468296
      template_speed_mps: 1.899999999999529
      anchor_speed_mps: 2.1916365274268705
      anchor_flight_fraction: 0.5771492295166043
      fault: null
      setting: none
      beta_deg: 79.0
      tau: 0.0
    - label: none v 1.9 tau~0.000 beta 80.00 deg v~ 1.662 T 174 ms p 3 seed 101
      stance_s: 0.07744795708323134
      flight_s: 0.0966752269984315
      template_speed_mps: 1.8999999999997506
      anchor_speed_mps: 1.9694984649799774
      anchor_flight_fraction: 0.5919119228976187
      fault: null
      setting: none
      beta_deg: 80.0
      tau: 0.0
    - label: none v 1.9 tau~0.000 beta 80.00 deg v~ 1.662 T 174 ms p 3 seed 102
      stance_s: 0.07744795708323134
      flight_s: 0.0966752269984315
      template_speed_mps: 1.8999999999997506
      anchor_speed_mps: 2.019469447906457
      anchor_flight_fraction: 0.6447722662471127
      fault: null
      setting: none
      beta_deg: 80.0
      tau: 0.0
    - label: none v 1.9 tau~0.000 beta 81.00 deg v~ 1.695 T 202 ms p 2 seed 101
      stance_s: 0.07753174580832224
      flight_s: 0.12455739348310577
      template_speed_mps: 1.8999999999999795
      anchor_speed_mps: 1.7751539443261737
      anchor_flight_fraction: 0.5905061324217105
      fault: null
      setting: none
      beta_deg: 81.0
      tau: 0.0
    - label: none v 1.9 tau~0.000 beta 81.00 deg v~ 1.695 T 202 ms p 2 seed 102
      stance_s: 0.07753174580832224
      flight_s: 0.12455739348310577
      template_speed_mps: 1.8999999999999795
      anchor_speed_mps: 1.6238265810195482
      anchor_flight_fraction: 0.4839275238735388
      fault: null
      setting: none
      beta_deg: 81.0
      tau: 0.0
    - label: none v 1.9 tau~0.000 beta 82.00 deg v~ 1.738 T 231 ms p 2 seed 101
      stance_s: 0.07730477578933939
      flight_s: 0.15355976010791483
      template_speed_mps: 1.8999999999991644
      anchor_speed_mps: 1.3578320241455037
      anchor_flight_fraction: 0.5452473031059806
      fault: null
      setting: none
      beta_deg: 82.0
      tau: 0.0
    - label: none v 1.9 tau~0.000 beta 82.00 deg v~ 1.738 T 231 ms p 2 seed 102
      stance_s: 0.07730477578933939
      flight_s: 0.15355976010791483
      template_speed_mps: 1.8999999999991644
      anchor_speed_mps: 1.8118040454785913
      anchor_flight_fraction: 0.5889965273721549
      fault: null
      setting: none
      beta_deg: 82.0
      tau: 0.0
    - label: none v 1.9 tau~0.000 beta 79.58 deg v~ 1.650 T 163 ms p 4 seed 101
      stance_s: 0.07731952932164286
      flight_s: 0.08544209800476538
      template_speed_mps: 1.9000000000000012
      anchor_speed_mps: 1.9777433664315727
      anchor_flight_fraction: 0.6790804841859743
      fault: null
      setting: none
      beta_deg: 79.58192316484336
      tau: 0.0
    - label: none v 1.9 tau~0.000 beta 79.58 deg v~ 1.650 T 163 ms p 4 seed 102
      stance_s: 0.07731952932164286
      flight_s: 0.08544209800476538
      template_speed_mps: 1.9000000000000012
      anchor_speed_mps: 2.052196411269322
      anchor_flight_fraction: 0.6152284103142976
      fault: null
      setting: none
      beta_deg: 79.58192316484336
      tau: 0.0
    - label: none v 1.9 tau~0.000 beta 81.12 deg v~ 1.700 T 205 ms p 2 seed 101
      stance_s: 0.07752112990222668
      flight_s: 0.1279178851621111
      template_speed_mps: 1.8999999999999988
      anchor_speed_mps: 1.7678721543307083
      anchor_flight_fraction: 0.5752013754602959
      fault: null
      setting: none
      beta_deg: 81.1176395498013
      tau: 0.0
    - label: none v 1.9 tau~0.000 beta 81.12 deg v~ 1.700 T 205 ms p 2 seed 102
      stance_s: 0.07752112990222668
      flight_s: 0.1279178851621111
      template_speed_mps: 1.8999999999999988
      anchor_speed_mps: 1.6723033235889193
      anchor_flight_fraction: 0.5342567677062091
      fault: null
      setting: none
      beta_deg: 81.1176395498013
      tau: 0.0
    - label: none v 2 tau~0.000 beta 79.00 deg v~ 1.708 T 131 ms p 4 seed 101
      stance_s: 0.07458336138317193
      flight_s: 0.05608235700207038
      template_speed_mps: 1.9999999999999836
      anchor_speed_mps: 2.3871500905205845
      anchor_flight_fraction: 0.6021896425486004
      fault: null
      setting: none
      beta_deg: 79.0
      tau: 0.0
    - label: none v 2 tau~0.000 beta 79.00 deg v~ 1.708 T 131 ms p 4 seed 102
      stance_s: 0.07458336138317193
      flight_s: 0.05608235700207038
      template_speed_mps: 1.9999999999999836
      anchor_speed_mps: 2.417262040006889
      anchor_flight_fraction: 0.6302926092298242
      fault: null
      setting: none
      beta_deg: 79.0
      tau: 0.0
    - label: none v 2 tau~0.000 beta 80.00 deg v~ 1.726 T 155 ms p 4 seed 101
      stance_s: 0.07538638864075463
      flight_s: 0.07915722200510321
      template_speed_mps: 1.9999999999996478
      anchor_speed_mps: 2.0105817074553745
      anchor_flight_fraction: 0.4757170203213361
      fault: null
      setting: none
      beta_deg: 80.0
      tau: 0.0
    - label: none v 2 tau~0.000 beta 80.00 deg v~ 1.726 T 155 ms p 4 seed 102
      stance_s: 0.07538638864075463
      flight_s: 0.07915722200510321
      template_speed_mps: 1.9999999999996478
      anchor_speed_mps: 2.1061190046265756
      anchor_flight_fraction: 0.6535181770237234
      fault: null
      setting: none
      beta_deg: 80.0
      tau: 0.0
    - label: none v 2 tau~0.000 beta 81.00 deg v~ 1.751 T 180 ms p 2 seed 101
      stance_s: 0.07588092234103722
      flight_s: 0.10422490908626476
      template_speed_mps: 2.0000000000000004
      anchor_speed_mps: 1.7134644872239124
      anchor_flight_fraction: 0.6714328344890257
      fault: null
      setting: none
      beta_deg: 81.0
      tau: 0.0
    - label: none v 2 tau~0.000 beta 81.00 deg v~ 1.751 T 180 ms p 2 seed 102
      stance_s: 0.07588092234103722
      flight_s: 0.10422490908626476
      template_speed_mps: 2.0000000000000004
      anchor_speed_mps: 1.7539025573020564
      anchor_flight_fraction: 0.6068271875591409
      fault: null
      setting: none
      beta_deg: 81.0
      tau: 0.0
    - label: none v 2 tau~0.000 beta 82.00 deg v~ 1.783 T 207 ms p 2 seed 101
      stance_s: 0.07606724123058727
      flight_s: 0.13093452756671048
      template_speed_mps: 1.9999999999996625
      anchor_speed_mps: 1.6739278520079182
      anchor_flight_fraction: 0.6579464957782876
      fault: null
      setting: none
      beta_deg: 82.0
      tau: 0.0
    - label: none v 2 tau~0.000 beta 82.00 deg v~ 1.783 T 207 ms p 2 seed 102
      stance_s: 0.07606724123058727
      flight_s: 0.13093452756671048
      template_speed_mps: 1.9999999999996625
      anchor_speed_mps: 1.6577604542038444
      anchor_flight_fraction: 0.45687762851219843
      fault: null
      setting: none
      beta_deg: 82.0
      tau: 0.0
    - label: none v 2 tau~0.000 beta 83.00 deg v~ 1.824 T 235 ms p 2 seed 101
      stance_s: 0.07594178409555885
      flight_s: 0.15896618445260546
      template_speed_mps: 1.9999999999993316
      anchor_speed_mps: 1.7192951256840683
      anchor_flight_fraction: 0.6894439994978591
      fault: null
      setting: none
      beta_deg: 83.0
      tau: 0.0
    - label: none v 2 tau~0.000 beta 83.00 deg v~ 1.824 T 235 ms p 2 seed 102
      stance_s: 0.07594178409555885
      flight_s: 0.15896618445260546
      template_speed_mps: 1.9999999999993316
      anchor_speed_mps: 1.6222452079504759
      anchor_flight_fraction: 0.6425149209336936
      fault: null
      setting: none
      beta_deg: 83.0
      tau: 0.0
    - label: none v 2 tau~0.000 beta 84.00 deg v~ 1.873 T 264 ms p 2 seed 101
      stance_s: 0.07549590318700876
      flight_s: 0.1880442718802352
      template_speed_mps: 1.999999999998069
      anchor_speed_mps: 1.406498678518534
      anchor_flight_fraction: 0.6730607379401478
      fault: null
      setting: none
      beta_deg: 84.0
      tau: 0.0
    - label: none v 2 tau~0.000 beta 84.00 deg v~ 1.873 T 264 ms p 2 seed 102
      stance_s: 0.07549590318700876
      flight_s: 0.1880442718802352
      template_speed_mps: 1.999999999998069
      anchor_speed_mps: 1.2692600466745874
      anchor_flight_fraction: 0.6472251791402933
      fault: null
      setting: none
      beta_deg: 84.0
      tau: 0.0
    - label: none v 2 tau~0.000 beta 82.43 deg v~ 1.800 T 219 ms p 2 seed 101
      stance_s: 0.07605162634886982
      flight_s: 0.1429132036411971
      template_speed_mps: 2.0000000000000018
      anchor_speed_mps: 1.8874519777875387
      anchor_flight_fraction: 0.5580703109341731
      fault: null
      setting: none
      beta_deg: 82.43249948128297
      tau: 0.0
    - label: none v 2 tau~0.000 beta 82.43 deg v~ 1.800 T 219 ms p 2 seed 102
      stance_s: 0.07605162634886982
      flight_s: 0.1429132036411971
      template_speed_mps: 2.0000000000000018
      anchor_speed_mps: 1.5135477979805296
      anchor_flight_fraction: 0.622231946647253
      fault: null
      setting: none
      beta_deg: 82.43249948128297
      tau: 0.0
    - label: none v 2 tau~0.000 beta 83.55 deg v~ 1.850 T 251 ms p 2 seed 101
      stance_s: 0.07573576242784807
      flight_s: 0.17492172398907363
      template_speed_mps: 1.9999999999999993
      anchor_speed_mps: 1.490223558547824
      anchor_flight_fraction: 0.687999041418817
      fault: null
      setting: none
      beta_deg: 83.55262323478937
      tau: 0.0
    - label: none v 2 tau~0.000 beta 83.55 deg v~ 1.850 T 251 ms p 2 seed 102
      stance_s: 0.07573576242784807
      flight_s: 0.17492172398907363
      template_speed_mps: 1.9999999999999993
      anchor_speed_mps: 1.4664979789256312
      anchor_flight_fraction: 0.6134390869784139
      fault: null
      setting: none
      beta_deg: 83.55262323478937
      tau: 0.0
    - label: none v 2.1 tau~0.000 beta 80.00 deg v~ 1.797 T 139 ms p 4 seed 101
      stance_s: 0.07307181101651095
      flight_s: 0.06551962634778843
      template_speed_mps: 2.1000000000000005
      anchor_speed_mps: 2.3055631352751056
      anchor_flight_fraction: 0.6033270565513051
      fault: null
      setting: none
      beta_deg: 80.0
      tau: 0.0
    - label: none v 2.1 tau~0.000 beta 80.00 deg v~ 1.797 T 139 ms p 4 seed 102
      stance_s: 0.07307181101651095
      flight_s: 0.06551962634778843
      template_speed_mps: 2.1000000000000005
      anchor_speed_mps: 1.8744324833329638
      anchor_flight_fraction: 0.6558284282979057
      fault: null
      setting: none
      beta_deg: 80.0
      tau: 0.0
    - label: none v 2.1 tau~0.000 beta 81.00 deg v~ 1.815 T 162 ms p 3 seed 101
      stance_s: 0.07390092351502034
      flight_s: 0.08770194827812959
      template_speed_mps: 2.0999999999999415
      anchor_speed_mps: 2.3986611320796802
      anchor_flight_fraction: 0.6363176648502855
      fault: null
      setting: none
      beta_deg: 81.0
      tau: 0.0
    - label: none v 2.1 tau~0.000 beta 81.00 deg v~ 1.815 T 162 ms p 3 seed 102
      stance_s: 0.07390092351502034
      flight_s: 0.08770194827812959
      template_speed_mps: 2.0999999999999415
      anchor_speed_mps: 2.418096232832615
      anchor_flight_fraction: 0.6735517717229137
      fault: null
      setting: none
      beta_deg: 81.0
      tau: 0.0
    - label: none v 2.1 tau~0.000 beta 82.00 deg v~ 1.840 T 186 ms p 2 seed 101
      stance_s: 0.07444409906220067
      flight_s: 0.11182831576680305
      template_speed_mps: 2.0999999999999654
      anchor_speed_mps: 1.872459218436334
      anchor_flight_fraction: 0.5934416610477765
      fault: null
      setting: none
      beta_deg: 82.0
      tau: 0.0
    - label: none v 2.1 tau~0.000 beta 82.00 deg v~ 1.840 T 186 ms p 2 seed 102
      stance_s: 0.07444409906220067
      flight_s: 0.11182831576680305
      template_speed_mps: 2.0999999999999654
      anchor_speed_mps: 1.5628251088064578
      anchor_flight_fraction: 0.6304994813083072
      fault: null
      setting: none
      beta_deg: 82.0
      tau: 0.0
    - label: none v 2.1 tau~0.000 beta 83.00 deg v~ 1.872 T 212 ms p 2 seed 101
      stance_s: 0.07469206279608098
      flight_s: 0.13764755503615853
      template_speed_mps: 2.0999999999998153
      anchor_speed_mps: 1.5406114392430972
      anchor_flight_fraction: 0.5401179144696255
      fault: null
      setting: none
      beta_deg: 83.0
      tau: 0.0
    - label: none v 2.1 tau~0.000 beta 83.00 deg v~ 1.872 T 212 ms p 2 seed 102
      stance_s: 0.07469206279608098
      flight_s: 0.13764755503615853
      template_speed_mps: 2.0999999999998153
      anchor_speed_mps: 1.6415311238266994
      anchor_flight_fraction: 0.6333578362505197
      fault: null
      setting: none
      beta_deg: 83.0
      tau: 0.0
    - label: none v 2.1 tau~0.000 beta 84.00 deg v~ 1.911 T 240 ms p 2 seed 101
      stance_s: 0.07463278973868298
      flight_s: 0.16491529872955474
      template_speed_mps: 2.099999999999944
      anchor_speed_mps: 1.5836901678579336
      anchor_flight_fraction: 0.6892308470041059
      fault: null
      setting: none
      beta_deg: 84.0
      tau: 0.0
    - label: none v 2.1 tau~0.000 beta 84.00 deg v~ 1.911 T 240 ms p 2 seed 102
      stance_s: 0.07463278973868298
      flight_s: 0.16491529872955474
      template_speed_mps: 2.099999999999944
      anchor_speed_mps: 1.5280853380409452
      anchor_flight_fraction: 0.6170904832714631
      fault: null
      setting: none
      beta_deg: 84.0
      tau: 0.0
    - label: none v 2.1 tau~0.000 beta 85.00 deg v~ 1.958 T 268 ms p 2 seed 101
      stance_s: 0.07425019428754927
      flight_s: 0.19340914566868825
      template_speed_mps: 2.099999999999957
      anchor_speed_mps: 1.4509892141116691
      anchor_flight_fraction: 0.6346021237198387
      fault: null
      setting: none
      beta_deg: 85.0
      tau: 0.0
    - label: none v 2.1 tau~0.000 beta 85.00 deg v~ 1.958 T 268 ms p 2 seed 102
      stance_s: 0.07425019428754927
      flight_s: 0.19340914566868825
      template_speed_mps: 2.099999999999957
      anchor_speed_mps: 1.370531976095364
      anchor_flight_fraction: 0.6567734302697501
      fault: null
      setting: none
      beta_deg: 85.0
      tau: 0.0
    - label: none v 2.1 tau~0.000 beta 86.00 deg v~ 2.013 T 296 ms p 2 seed 101
      stance_s: 0.07352338802164532
      flight_s: 0.2229382167282362
      template_speed_mps: 2.0999999999989676
      anchor_speed_mps: 1.148798585570007
      anchor_flight_fraction: 0.5663616806574141
      fault: null
      setting: none
      beta_deg: 86.0
      tau: 0.0
    - label: none v 2.1 tau~0.000 beta 86.00 deg v~ 2.013 T 296 ms p 2 seed 102
      stance_s: 0.07352338802164532
      flight_s: 0.2229382167282362
      template_speed_mps: 2.0999999999989676
      anchor_speed_mps: 1.179436949235777
      anchor_flight_fraction: 0.5807918033128944
      fault: null
      setting: none
      beta_deg: 86.0
      tau: 0.0
    - label: none v 2.1 tau~0.000 beta 80.20 deg v~ 1.800 T 143 ms p 6 seed 101
      stance_s: 0.07326157023009534
      flight_s: 0.06982333660697465
      template_speed_mps: 2.0999999999999988
      anchor_speed_mps: 2.291014761398911
      anchor_flight_fraction: 0.5734566662611167
      fault: null
      setting: none
      beta_deg: 80.20160036030067
      tau: 0.0
    - label: none v 2.1 tau~0.000 beta 80.20 deg v~ 1.800 T 143 ms p 6 seed 102
      stance_s: 0.07326157023009534
      flight_s: 0.06982333660697465
      template_speed_mps: 2.0999999999999988
      anchor_speed_mps: 2.507966439418239
      anchor_flight_fraction: 0.6476239816134534
      fault: null
      setting: none
      beta_deg: 80.20160036030067
      tau: 0.0
    - label: none v 2.1 tau~0.000 beta 82.34 deg v~ 1.850 T 195 ms p 2 seed 101
      stance_s: 0.07456309524913733
      flight_s: 0.12051903882196807
      template_speed_mps: 2.0999999999999988
      anchor_speed_mps: 1.8314817012955074
      anchor_flight_fraction: 0.6845160525546229
      fault: null
      setting: none
      beta_deg: 82.34350121540993
      tau: 0.0
    - label: none v 2.1 tau~0.000 beta 82.34 deg v~ 1.850 T 195 ms p 2 seed 102
      stance_s: 0.07456309524913733
      flight_s: 0.12051903882196807
      template_speed_mps: 2.0999999999999988
      anchor_speed_mps: 1.8512354790400556
      anchor_flight_fraction: 0.6389362891130312
      fault: null
      setting: none
      beta_deg: 82.34350121540993
      tau: 0.0
    - label: none v 2.1 tau~0.000 beta 83.74 deg v~ 1.900 T 232 ms p 2 seed 101
      stance_s: 0.07467914512631557
      flight_s: 0.15758155713143712
      template_speed_mps: 2.1
      anchor_speed_mps: 1.591815034486748
      anchor_flight_fraction: 0.5833930031447415
      fault: null
      setting: none
      beta_deg: 83.73573416079732
      tau: 0.0
    - label: none v 2.1 tau~0.000 beta 83.74 deg v~ 1.900 T 232 ms p 2 seed 102
      stance_s: 0.07467914512631557
      flight_s: 0.15758155713143712
      template_speed_mps: 2.1
      anchor_speed_mps: 1.4966801433541128
      anchor_flight_fraction: 0.5066547767388179
      fault: null
      setting: none
      beta_deg: 83.73573416079732
      tau: 0.0
    - label: none v 2.1 tau~0.000 beta 84.84 deg v~ 1.950 T 263 ms p 2 seed 101
      stance_s: 0.07433557870888396
      flight_s: 0.18868039087161673
      template_speed_mps: 2.0999999999999988
      anchor_speed_mps: 1.4715943280682713
      anchor_flight_fraction: 0.6878466150969947
      fault: null
      setting: none
      beta_deg: 84.83668740361212
      tau: 0.0
    - label: none v 2.1 tau~0.000 beta 84.84 deg v~ 1.950 T 263 ms p 2 seed 102
      stance_s: 0.07433557870888396
      flight_s: 0.18868039087161673
      template_speed_mps: 2.0999999999999988
      anchor_speed_mps: 1.04649675951051
      anchor_flight_fraction: 0.48856827921824336
      fault: null
      setting: none
      beta_deg: 84.83668740361212
      tau: 0.0
    - label: none v 2.1 tau~0.000 beta 85.78 deg v~ 2.000 T 290 ms p 2 seed 101
      stance_s: 0.07371683065174069
      flight_s: 0.21626156890340617
      template_speed_mps: 2.0999999999999965
      anchor_speed_mps: 1.1777455411183357
      anchor_flight_fraction: 0.5671262692724334
      fault: null
      setting: none
      beta_deg: 85.77664883611037
      tau: 0.0
    - label: none v 2.1 tau~0.000 beta 85.78 deg v~ 2.000 T 290 ms p 2 seed 102
      stance_s: 0.07371683065174069
      flight_s: 0.21626156890340617
      template_speed_mps: 2.0999999999999965
      anchor_speed_mps: 1.1808274422618859
      anchor_flight_fraction: 0.5717827978584615
      fault: null
      setting: none
      beta_deg: 85.77664883611037
      tau: 0.0
    - label: 500k v 1.4 tau~0.400 beta 84.31 deg v~ 1.265 T 139 ms p 4 seed 101
      stance_s: 0.07035089587405469
      flight_s: 0.06866285327275605
      template_speed_mps: 1.3999999999999988
      anchor_speed_mps: 1.394193538482426
      anchor_flight_fraction: 0.5765127041871974
      fault: null
      setting: 500k
      beta_deg: 84.30846626052212
      tau: 0.4
    - label: 500k v 1.4 tau~0.400 beta 84.31 deg v~ 1.265 T 139 ms p 4 seed 102
      stance_s: 0.07035089587405469
      flight_s: 0.06866285327275605
      template_speed_mps: 1.3999999999999988
      anchor_speed_mps: 1.6603032584086994
      anchor_flight_fraction: 0.6011208775453513
      fault: null
      setting: 500k
      beta_deg: 84.30846626052212
      tau: 0.4
    - label: 500k v 1.4 tau~0.500 beta 86.46 deg v~ 1.282 T 148 ms p 4 seed 101
      stance_s: 0.06717795173312054
      flight_s: 0.08118379082331909
      template_speed_mps: 1.3999999999040715
      anchor_speed_mps: 1.6070631887276936
      anchor_flight_fraction: 0.6073852271487811
      fault: null
      setting: 500k
      beta_deg: 86.45579540790256
      tau: 0.5
    - label: 500k v 1.4 tau~0.500 beta 86.46 deg v~ 1.282 T 148 ms p 4 seed 102
      stance_s: 0.06717795173312054
      flight_s: 0.08118379082331909
      template_speed_mps: 1.3999999999040715
      anchor_speed_mps: 1.698350540282279
      anchor_flight_fraction: 0.6219135974340475
      fault: null
      setting: 500k
      beta_deg: 86.45579540790256
      tau: 0.5
    - label: 500k v 1.4 tau~0.600 beta 88.40 deg v~ 1.297 T 156 ms p 6 seed 101
      stance_s: 0.06446132040348158
      flight_s: 0.09167335120031883
      template_speed_mps: 1.3999999999933963
      anchor_speed_mps: 1.5399752762638563
      anchor_flight_fraction: 0.6261508709742855
      fault: null
      setting: 500k
      beta_deg: 88.39711817020479
      tau: 0.6
    - label: 500k v 1.4 tau~0.600 beta 88.40 deg v~ 1.297 T 156 ms p 6 seed 102
      stance_s: 0.06446132040348158
      flight_s: 0.09167335120031883
      template_speed_mps: 1.3999999999933963
      anchor_speed_mps: 1.686001505895759
      anchor_flight_fraction: 0.5955425520426016
      fault: null
      setting: 500k
      beta_deg: 88.39711817020479
      tau: 0.6
    - label: 500k v 1.4 tau~0.675 beta 89.75 deg v~ 1.308 T 161 ms p 6 seed 101
      stance_s: 0.06263198781694915
      flight_s: 0.09856193323697775
      template_speed_mps: 1.3999999999999972
      anchor_speed_mps: 1.5248204401377365
      anchor_flight_fraction: 0.6283682509792643
      fault: null
      setting: 500k
      beta_deg: 89.74999999999999
      tau: 0.6753134930038419
    - label: 500k v 1.4 tau~0.675 beta 89.75 deg v~ 1.308 T 161 ms p 6 seed 102
      stance_s: 0.06263198781694915
      flight_s: 0.09856193323697775
      template_speed_mps: 1.3999999999999972
      anchor_speed_mps: 1.6375418812885656
      anchor_flight_fraction: 0.6541984113291697
      fault: null
      setting: 500k
      beta_deg: 89.74999999999999
      tau: 0.6753134930038419
    - label: 500k v 1.5 tau~0.400 beta 84.28 deg v~ 1.341 T 136 ms p 4 seed 101
      stance_s: 0.06730920778765916
      flight_s: 0.06866998756366913
      template_speed_mps: 1.4999999999999987
      anchor_speed_mps: 1.674162907346712
      anchor_flight_fraction: 0.5999870811900289
      fault: null
      setting: 500k
      beta_deg: 84.28464367770482
      tau: 0.4
    - label: 500k v 1.5 tau~0.400 beta 84.28 deg v~ 1.341 T 136 ms p 4 seed 102
      stance_s: 0.06730920778765916
      flight_s: 0.06866998756366913
      template_speed_mps: 1.4999999999999987
      anchor_speed_mps: 1.7168882637121292
      anchor_flight_fraction: 0.6011212685720364
      fault: null
      setting: 500k
      beta_deg: 84.28464367770482
      tau: 0.4
    - label: 500k v 1.5 tau~0.500 beta 86.40 deg v~ 1.358 T 146 ms p 4 seed 101
      stance_s: 0.06466452503049579
      flight_s: 0.0815477191486035
      template_speed_mps: 1.4999999999999996
      anchor_speed_mps: 1.7857005522621223
      anchor_flight_fraction: 0.6075030871933698
      fault: null
      setting: 500k
      beta_deg: 86.40264174164362
      tau: 0.5
    - label: 500k v 1.5 tau~0.500 beta 86.40 deg v~ 1.358 T 146 ms p 4 seed 102
      stance_s: 0.06466452503049579
      flight_s: 0.0815477191486035
      template_speed_mps: 1.4999999999999996
      anchor_speed_mps: 1.758835615775186
      anchor_flight_fraction: 0.5860805512032585
      fault: null
      setting: 500k
      beta_deg: 86.40264174164362
      tau: 0.5
    - label: 500k v 1.5 tau~0.600 beta 88.30 deg v~ 1.373 T 155 ms p 6 seed 101
      stance_s: 0.06232539912547982
      flight_s: 0.09241271422529057
      template_speed_mps: 1.499999999989002
      anchor_speed_mps: 1.7670874848721134
      anchor_flight_fraction: 0.6137672653214059
      fault: null
      setting: 500k
      beta_deg: 88.30434500071978
      tau: 0.6
    - label: 500k v 1.5 tau~0.600 beta 88.30 deg v~ 1.373 T 155 ms p 6 seed 102
      stance_s: 0.06232539912547982
      flight_s: 0.09241271422529057
      template_speed_mps: 1.499999999989002
      anchor_speed_mps: 1.765031283437051
      anchor_flight_fraction: 0.6790838443759639
      fault: null
      setting: 500k
      beta_deg: 88.30434500071978
      tau: 0.6
    - label: 500k v 1.5 tau~0.683 beta 89.75 deg v~ 1.385 T 161 ms p 6 seed 101
      stance_s: 0.06056224481086826
      flight_s: 0.10025804632327066
      template_speed_mps: 1.499999999999998
      anchor_speed_mps: 1.6202479320857235
      anchor_flight_fraction: 0.5788131104499609
      fault: null
      setting: 500k
      beta_deg: 89.74999999999999
      tau: 0.6828238564615852
    - label: 500k v 1.5 tau~0.683 beta 89.75 deg v~ 1.385 T 161 ms p 6 seed 102
      stance_s: 0.06056224481086826
      flight_s: 0.10025804632327066
      template_speed_mps: 1.499999999999998
      anchor_speed_mps: 1.6402890136866455
      anchor_flight_fraction: 0.5791797251633152
      fault: null
      setting: 500k
      beta_deg: 89.74999999999999
      tau: 0.6828238564615852
    - label: 500k v 1.6 tau~0.400 beta 84.28 deg v~ 1.418 T 133 ms p 4 seed 101
      stance_s: 0.0645395781799118
      flight_s: 0.06827984794991387
      template_speed_mps: 1.599999999999999
      anchor_speed_mps: 1.9141672091903021
      anchor_flight_fraction: 0.605264096396993
      fault: null
      setting: 500k
      beta_deg: 84.27672280018362
      tau: 0.4
    - label: 500k v 1.6 tau~0.400 beta 84.28 deg v~ 1.418 T 133 ms p 4 seed 102
      stance_s: 0.0645395781799118
      flight_s: 0.06827984794991387
      template_speed_mps: 1.599999999999999
      anchor_speed_mps: 1.852657038692458
      anchor_flight_fraction: 0.5923448984821121
      fault: null
      setting: 500k
      beta_deg: 84.27672280018362
      tau: 0.4
    - label: 500k v 1.6 tau~0.500 beta 86.38 deg v~ 1.435 T 144 ms p 4 seed 101
      stance_s: 0.06234926485364766
      flight_s: 0.08149069246048343
      template_speed_mps: 1.6000000000000014
      anchor_speed_mps: 1.6585118148424818
      anchor_flight_fraction: 0.6012713424648182
      fault: null
      setting: 500k
      beta_deg: 86.37540573013088
      tau: 0.5
    - label: 500k v 1.6 tau~0.500 beta 86.38 deg v~ 1.435 T 144 ms p 4 seed 102
      stance_s: 0.06234926485364766
      flight_s: 0.08149069246048343
      template_speed_mps: 1.6000000000000014
      anchor_speed_mps: 1.9027575124506917
      anchor_flight_fraction: 0.6077558813355612
      fault: null
      setting: 500k
      beta_deg: 86.37540573013088
      tau: 0.5
    - label: 500k v 1.6 tau~0.600 beta 88.25 deg v~ 1.450 T 153 ms p 6 seed 101
      stance_s: 0.060343448730178294
      flight_s: 0.09270669642899888
      template_speed_mps: 1.5999999999999983
      anchor_speed_mps: 1.6556173036069566
      anchor_flight_fraction: 0.645205836454663
      fault: null
      setting: 500k
      beta_deg: 88.24786731070736
      tau: 0.6
    - label: 500k v 1.6 tau~0.600 beta 88.25 deg v~ 1.450 T 153 ms p 6 seed 102
      stance_s: 0.060343448730178294
      flight_s: 0.09270669642899888
      template_speed_mps: 1.5999999999999983
      anchor_speed_mps: 1.817789282240301
      anchor_flight_fraction: 0.6870782089130625
      fault: null
      setting: 500k
      beta_deg: 88.24786731070736
      tau: 0.6
    - label: 500k v 1.6 tau~0.688 beta 89.75 deg v~ 1.462 T 160 ms p 6 seed 101
      stance_s: 0.058702731696103454
      flight_s: 0.10132287309438263
      template_speed_mps: 1.599999999999998
      anchor_speed_mps: 1.6235781775087246
      anchor_flight_fraction: 0.5125799928460845
      fault: null
      setting: 500k
      beta_deg: 89.74999999999999
      tau: 0.688012567972391
    - label: 500k v 1.6 tau~0.688 beta 89.75 deg v~ 1.462 T 160 ms p 6 seed 102
      stance_s: 0.058702731696103454
      flight_s: 0.10132287309438263
      template_speed_mps: 1.599999999999998
      anchor_speed_mps: 1.7503133467754937
      anchor_flight_fraction: 0.6461831526769324
      fault: null
      setting: 500k
      beta_deg: 89.74999999999999
      tau: 0.688012567972391
    - label: 500k v 1.9 tau~0.400 beta 84.24 deg v~ 1.653 T 123 ms p 4 seed 101
      stance_s: 0.057234923714905545
      flight_s: 0.06542459913205177
      template_speed_mps: 1.8999999999988602
      anchor_speed_mps: 2.050872361768053
      anchor_flight_fraction: 0.6764848610634274
      fault: null
      setting: 500k
      beta_deg: 84.23766202793142
      tau: 0.4
    - label: 500k v 1.9 tau~0.400 beta 84.24 deg v~ 1.653 T 123 ms p 4 seed 102
      stance_s: 0.057234923714905545
      flight_s: 0.06542459913205177
      template_speed_mps: 1.8999999999988602
      anchor_speed_mps: 2.0866954021537043
      anchor_flight_fraction: 0.6685199297007656
      fault: null
      setting: 500k
      beta_deg: 84.23766202793142
      tau: 0.4
    - label: 500k v 1.9 tau~0.500 beta 86.33 deg v~ 1.668 T 136 ms p 4 seed 101
      stance_s: 0.056128792823634886
      flight_s: 0.07941423692958038
      template_speed_mps: 1.8999999999999992
      anchor_speed_mps: 1.8295774210600002
      anchor_flight_fraction: 0.6542154070045934
      fault: null
      setting: 500k
      beta_deg: 86.32755361632343
      tau: 0.5
    - label: 500k v 1.9 tau~0.500 beta 86.33 deg v~ 1.668 T 136 ms p 4 seed 102
      stance_s: 0.056128792823634886
      flight_s: 0.07941423692958038
      template_speed_mps: 1.8999999999999992
      anchor_speed_mps: 2.0619934820537997
      anchor_flight_fraction: 0.6747110884116043
      fault: null
      setting: 500k
      beta_deg: 86.32755361632343
      tau: 0.5
    - label: 500k v 1.9 tau~0.600 beta 88.16 deg v~ 1.682 T 146 ms p 4 seed 101
      stance_s: 0.0549458225787214
      flight_s: 0.09149556862120849
      template_speed_mps: 1.8999999999999992
      anchor_speed_mps: 2.1481727789910763
      anchor_flight_fraction: 0.6776079797672485
      fault: null
      setting: 500k
      beta_deg: 88.16022425022055
      tau: 0.6
    - label: 500k v 1.9 tau~0.600 beta 88.16 deg v~ 1.682 T 146 ms p 4 seed 102
      stance_s: 0.0549458225787214
      flight_s: 0.09149556862120849
      template_speed_mps: 1.8999999999999992
      anchor_speed_mps: 1.908575497045426
      anchor_flight_fraction: 0.6255690599421415
      fault: null
      setting: 500k
      beta_deg: 88.16022425022055
      tau: 0.6
    - label: 500k v 1.9 tau~0.697 beta 89.75 deg v~ 1.695 T 156 ms p 3 seed 101
      stance_s: 0.0537776458347885
      flight_s: 0.10178263684607093
      template_speed_mps: 1.8999999999999984
      anchor_speed_mps: .nan
      anchor_flight_fraction: .nan
      fault: 'fell over: roll 17.5 deg, pitch -60.2 deg (limit 60) at t = 2.900 s'
      setting: 500k
      beta_deg: 89.74999999999999
      tau: 0.6968293260410778
    - label: 500k v 1.9 tau~0.697 beta 89.75 deg v~ 1.695 T 156 ms p 3 seed 102
      stance_s: 0.0537776458347885
      flight_s: 0.10178263684607093
      template_speed_mps: 1.8999999999999984
      anchor_speed_mps: 1.9887807651555498
      anchor_flight_fraction: 0.5964279647793403
      fault: null
      setting: 500k
      beta_deg: 89.74999999999999
      tau: 0.6968293260410778
    - label: 500k v 2 tau~0.400 beta 84.20 deg v~ 1.732 T 119 ms p 4 seed 101
      stance_s: 0.055034926573983615
      flight_s: 0.06407627396607939
      template_speed_mps: 1.9999999999706808
      anchor_speed_mps: 2.268210839975243
      anchor_flight_fraction: 0.646541395689682
      fault: null
      setting: 500k
      beta_deg: 84.20163946720191
      tau: 0.4
    - label: 500k v 2 tau~0.400 beta 84.20 deg v~ 1.732 T 119 ms p 4 seed 102
      stance_s: 0.055034926573983615
      flight_s: 0.06407627396607939
      template_speed_mps: 1.9999999999706808
      anchor_speed_mps: 2.3176610346766546
      anchor_flight_fraction: 0.6578544014187939
      fault: null
      setting: 500k
      beta_deg: 84.20163946720191
      tau: 0.4
    - label: 500k v 2 tau~0.500 beta 86.30 deg v~ 1.746 T 132 ms p 4 seed 101
      stance_s: 0.05422302588741597
      flight_s: 0.07824148368048785
      template_speed_mps: 1.999999999999998
      anchor_speed_mps: 2.005068218747437
      anchor_flight_fraction: 0.5950593409843384
      fault: null
      setting: 500k
      beta_deg: 86.3012991617244
      tau: 0.5
    - label: 500k v 2 tau~0.500 beta 86.30 deg v~ 1.746 T 132 ms p 4 seed 102
      stance_s: 0.05422302588741597
      flight_s: 0.07824148368048785
      template_speed_mps: 1.999999999999998
      anchor_speed_mps: 2.1240518520676983
      anchor_flight_fraction: 0.7138095743217197
      fault: null
      setting: 500k
      beta_deg: 86.3012991617244
      tau: 0.5
    - label: 500k v 2 tau~0.600 beta 88.13 deg v~ 1.760 T 144 ms p 4 seed 101
      stance_s: 0.053270004424696864
      flight_s: 0.0905421057424266
      template_speed_mps: 2.0000000000000004
      anchor_speed_mps: 1.7817760964436757
      anchor_flight_fraction: 0.5832980633908885
      fault: null
      setting: 500k
      beta_deg: 88.13299887573326
      tau: 0.6
    - label: 500k v 2 tau~0.600 beta 88.13 deg v~ 1.760 T 144 ms p 4 seed 102
      stance_s: 0.053270004424696864
      flight_s: 0.0905421057424266
      template_speed_mps: 2.0000000000000004
      anchor_speed_mps: 2.1596166497486284
      anchor_flight_fraction: 0.7248872853312238
      fault: null
      setting: 500k
      beta_deg: 88.13299887573326
      tau: 0.6
    - label: 500k v 2 tau~0.699 beta 89.75 deg v~ 1.773 T 154 ms p 3 seed 101
      stance_s: 0.05225925446103049
      flight_s: 0.10128857757710319
      template_speed_mps: 1.9999999999908626
      anchor_speed_mps: 1.8262977603469572
      anchor_flight_fraction: 0.6174806812460669
      fault: null
      setting: 500k
      beta_deg: 89.74999999999999
      tau: 0.6990555734864439
    - label: 500k v 2 tau~0.699 beta 89.75 deg v~ 1.773 T 154 ms p 3 seed 102
      stance_s: 0.05225925446103049
      flight_s: 0.10128857757710319
      template_speed_mps: 1.9999999999908626
      anchor_speed_mps: 2.015486470060681
      anchor_flight_fraction: 0.6012025840496457
      fault: null
      setting: 500k
      beta_deg: 89.74999999999999
      tau: 0.6990555734864439
    - label: 500k v 2.1 tau~0.400 beta 84.15 deg v~ 1.811 T 116 ms p 3 seed 101
      stance_s: 0.05292668986852846
      flight_s: 0.06259362996043846
      template_speed_mps: 2.099999999957896
      anchor_speed_mps: 2.045725406406869
      anchor_flight_fraction: 0.6563557766344563
      fault: null
      setting: 500k
      beta_deg: 84.14989977964697
      tau: 0.4
    - label: 500k v 2.1 tau~0.400 beta 84.15 deg v~ 1.811 T 116 ms p 3 seed 102
      stance_s: 0.05292668986852846
      flight_s: 0.06259362996043846
      template_speed_mps: 2.099999999957896
      anchor_speed_mps: 2.3113866045288485
      anchor_flight_fraction: 0.6994299518236028
      fault: null
      setting: 500k
      beta_deg: 84.14989977964697
      tau: 0.4
    - label: 500k v 2.1 tau~0.500 beta 86.26 deg v~ 1.825 T 129 ms p 4 seed 101
      stance_s: 0.05238240793878263
      flight_s: 0.07689091885139461
      template_speed_mps: 2.099999999990599
      anchor_speed_mps: .nan
      anchor_flight_fraction: .nan
      fault: 'fell over: roll -19.9 deg, pitch -60.4 deg (limit 60) at t = 3.270 s'
      setting: 500k
      beta_deg: 86.26402946490543
      tau: 0.5
    - label: 500k v 2.1 tau~0.500 beta 86.26 deg v~ 1.825 T 129 ms p 4 seed 102
      stance_s: 0.05238240793878263
      flight_s: 0.07689091885139461
      template_speed_mps: 2.099999999990599
      anchor_speed_mps: 2.123768468525908
      anchor_flight_fraction: 0.6223530427826547
      fault: null
      setting: 500k
      beta_deg: 86.26402946490543
      tau: 0.5
    - label: 500k v 2.1 tau~0.600 beta 88.10 deg v~ 1.838 T 141 ms p 4 seed 101
      stance_s: 0.051641280488933405
      flight_s: 0.08937491543243489
      template_speed_mps: 2.1
      anchor_speed_mps: 2.42359458034492
      anchor_flight_fraction: 0.6529576610728047
      fault: null
      setting: 500k
      beta_deg: 88.09943009975798
      tau: 0.6
    - label: 500k v 2.1 tau~0.600 beta 88.10 deg v~ 1.838 T 141 ms p 4 seed 102
      stance_s: 0.051641280488933405
      flight_s: 0.08937491543243489
      template_speed_mps: 2.1
      anchor_speed_mps: 2.0528371097278253
      anchor_flight_fraction: 0.651360656305143
      fault: null
      setting: 500k
      beta_deg: 88.09943009975798
      tau: 0.6
    - label: 500k v 2.1 tau~0.700 beta 89.73 deg v~ 1.851 T 151 ms p 2 seed 101
      stance_s: 0.050793818750665666
      flight_s: 0.1004270904248298
      template_speed_mps: 2.0999999999989076
      anchor_speed_mps: 2.1707177205182693
      anchor_flight_fraction: 0.6218307114109864
      fault: null
      setting: 500k
      beta_deg: 89.72798254020982
      tau: 0.7
    - label: 500k v 2.1 tau~0.700 beta 89.73 deg v~ 1.851 T 151 ms p 2 seed 102
      stance_s: 0.050793818750665666
      flight_s: 0.1004270904248298
      template_speed_mps: 2.0999999999989076
      anchor_speed_mps: 2.0162366202152477
      anchor_flight_fraction: 0.6085688280053072
      fault: null
      setting: 500k
      beta_deg: 89.72798254020982
      tau: 0.7
    - label: 500k v 2.1 tau~0.404 beta 84.25 deg v~ 1.812 T 116 ms p 3 seed 101
      stance_s: 0.05290889325192547
      flight_s: 0.06326632218829857
      template_speed_mps: 2.0999999999999996
      anchor_speed_mps: 2.1871716413381654
      anchor_flight_fraction: 0.6251684368805795
      fault: null
      setting: 500k
      beta_deg: 84.25
      tau: 0.4043903087121804
    - label: 500k v 2.1 tau~0.404 beta 84.25 deg v~ 1.812 T 116 ms p 3 seed 102
      stance_s: 0.05290889325192547
      flight_s: 0.06326632218829857
      template_speed_mps: 2.0999999999999996
      anchor_speed_mps: 2.249358196129428
      anchor_flight_fraction: 0.6572845752620516
      fault: null
      setting: 500k
      beta_deg: 84.25
      tau: 0.4043903087121804
    - label: 1M v 1.4 tau~0.500 beta 87.09 deg v~ 1.291 T 134 ms p 4 seed 101
      stance_s: 0.07326043793195204
      flight_s: 0.06047827871600622
      template_speed_mps: 1.4000000000004338
      anchor_speed_mps: 1.4116978628272734
      anchor_flight_fraction: 0.6267692560686225
      fault: null
      setting: 1M
      beta_deg: 87.08895738206485
      tau: 0.5
    - label: 1M v 1.4 tau~0.500 beta 87.09 deg v~ 1.291 T 134 ms p 4 seed 102
      stance_s: 0.07326043793195204
      flight_s: 0.06047827871600622
      template_speed_mps: 1.4000000000004338
      anchor_speed_mps: 1.377711461545185
      anchor_flight_fraction: 0.6112262067131881
      fault: null
      setting: 1M
      beta_deg: 87.08895738206485
      tau: 0.5
    - label: 1M v 1.4 tau~0.600 beta 89.33 deg v~ 1.306 T 141 ms p 4 seed 101
      stance_s: 0.07045568621842979
      flight_s: 0.07035476931853728
      template_speed_mps: 1.4000000000000012
      anchor_speed_mps: 1.4354428233447807
      anchor_flight_fraction: 0.6196486081632198
      fault: null
      setting: 1M
      beta_deg: 89.32960090779501
      tau: 0.6
    - label: 1M v 1.4 tau~0.600 beta 89.33 deg v~ 1.306 T 141 ms p 4 seed 102
      stance_s: 0.07045568621842979
      flight_s: 0.07035476931853728
      template_speed_mps: 1.4000000000000012
      anchor_speed_mps: 1.4197416112225187
      anchor_flight_fraction: 0.6034331235175078
      fault: null
      setting: 1M
      beta_deg: 89.32960090779501
      tau: 0.6
    - label: 1M v 1.4 tau~0.453 beta 86.00 deg v~ 1.284 T 130 ms p 3 seed 101
      stance_s: 0.07491177906538138
      flight_s: 0.05523473191479683
      template_speed_mps: 1.3999999999999992
      anchor_speed_mps: 1.3112613812014604
      anchor_flight_fraction: 0.5821627260937079
      fault: null
      setting: 1M
      beta_deg: 86.0
      tau: 0.4532725642739277
    - label: 1M v 1.4 tau~0.453 beta 86.00 deg v~ 1.284 T 130 ms p 3 seed 102
      stance_s: 0.07491177906538138
      flight_s: 0.05523473191479683
      template_speed_mps: 1.3999999999999992
      anchor_speed_mps: 1.413636049086587
      anchor_flight_fraction: 0.583989176504466
      fault: null
      setting: 1M
      beta_deg: 86.0
      tau: 0.4532725642739277
    - label: 1M v 1.4 tau~0.496 beta 87.00 deg v~ 1.290 T 133 ms p 4 seed 101
      stance_s: 0.07338805658149958
      flight_s: 0.06006127431501077
      template_speed_mps: 1.4000000000009651
      anchor_speed_mps: 1.3729706158004342
      anchor_flight_fraction: 0.6263881303214298
      fault: null
      setting: 1M
      beta_deg: 87.0
      tau: 0.4961305018010683
    - label: 1M v 1.4 tau~0.496 beta 87.00 deg v~ 1.290 T 133 ms p 4 seed 102
      stance_s: 0.07338805658149958
      flight_s: 0.06006127431501077
      template_speed_mps: 1.4000000000009651
      anchor_speed_mps: 1.3886136460895229
      anchor_flight_fraction: 0.6119082207295862
      fault: null
      setting: 1M
      beta_deg: 87.0
      tau: 0.4961305018010683
    - label: 1M v 1.4 tau~0.540 beta 88.00 deg v~ 1.297 T 137 ms p 4 seed 101
      stance_s: 0.07202543856023114
      flight_s: 0.06463763373452178
      template_speed_mps: 1.4000000000000006
      anchor_speed_mps: 1.4366386800411526
      anchor_flight_fraction: 0.6201756451426627
      fault: null
      setting: 1M
      beta_deg: 88.0
      tau: 0.5401148967656204
    - label: 1M v 1.4 tau~0.540 beta 88.00 deg v~ 1.297 T 137 ms p 4 seed 102
      stance_s: 0.07202543856023114
      flight_s: 0.06463763373452178
      template_speed_mps: 1.4000000000000006
      anchor_speed_mps: 1.427649647593722
      anchor_flight_fraction: 0.6139067428261795
      fault: null
      setting: 1M
      beta_deg: 88.0
      tau: 0.5401148967656204
    - label: 1M v 1.4 tau~0.585 beta 89.00 deg v~ 1.304 T 140 ms p 4 seed 101
      stance_s: 0.07081894439559969
      flight_s: 0.06897600639892743
      template_speed_mps: 1.4000000000182862
      anchor_speed_mps: 1.4879343607309798
      anchor_flight_fraction: 0.6457696059168668
      fault: null
      setting: 1M
      beta_deg: 89.0
      tau: 0.585033051769327
    - label: 1M v 1.4 tau~0.585 beta 89.00 deg v~ 1.304 T 140 ms p 4 seed 102
      stance_s: 0.07081894439559969
      flight_s: 0.06897600639892743
      template_speed_mps: 1.4000000000182862
      anchor_speed_mps: 1.4162366251632468
      anchor_flight_fraction: 0.6183885705335055
      fault: null
      setting: 1M
      beta_deg: 89.0
      tau: 0.585033051769327
    - label: 1M v 1.4 tau~0.596 beta 89.25 deg v~ 1.306 T 141 ms p 4 seed 101
      stance_s: 0.0705418307818615
      flight_s: 0.07002410647387676
      template_speed_mps: 1.4000000000001698
      anchor_speed_mps: 1.3834507164776062
      anchor_flight_fraction: 0.6165368925521093
      fault: null
      setting: 1M
      beta_deg: 89.25
      tau: 0.5963792683101955
    - label: 1M v 1.4 tau~0.596 beta 89.25 deg v~ 1.306 T 141 ms p 4 seed 102
      stance_s: 0.0705418307818615
      flight_s: 0.07002410647387676
      template_speed_mps: 1.4000000000001698
      anchor_speed_mps: 1.4553075206238366
      anchor_flight_fraction: 0.6234682231435743
      fault: null
      setting: 1M
      beta_deg: 89.25
      tau: 0.5963792683101955
    - label: 1M v 1.4 tau~0.608 beta 89.50 deg v~ 1.307 T 141 ms p 4 seed 101
      stance_s: 0.07027470210580741
      flight_s: 0.07105764041966153
      template_speed_mps: 1.4000000000000965
      anchor_speed_mps: 1.4063264523920416
      anchor_flight_fraction: 0.6243115568096066
      fault: null
      setting: 1M
      beta_deg: 89.49999999999999
      tau: 0.6077626646024988
    - label: 1M v 1.4 tau~0.608 beta 89.50 deg v~ 1.307 T 141 ms p 4 seed 102
      stance_s: 0.07027470210580741
      flight_s: 0.07105764041966153
      template_speed_mps: 1.4000000000000965
      anchor_speed_mps: 1.4345882582024316
      anchor_flight_fraction: 0.6309322063060309
      fault: null
      setting: 1M
      beta_deg: 89.49999999999999
      tau: 0.6077626646024988
    - label: 1M v 1.4 tau~0.619 beta 89.75 deg v~ 1.309 T 142 ms p 4 seed 101
      stance_s: 0.07001770579816664
      flight_s: 0.07207656687927305
      template_speed_mps: 1.4000000000023887
      anchor_speed_mps: 1.433986891559613
      anchor_flight_fraction: 0.6308258407441825
      fault: null
      setting: 1M
      beta_deg: 89.74999999999999
      tau: 0.6191777812061683
    - label: 1M v 1.4 tau~0.619 beta 89.75 deg v~ 1.309 T 142 ms p 4 seed 102
      stance_s: 0.07001770579816664
      flight_s: 0.07207656687927305
      template_speed_mps: 1.4000000000023887
      anchor_speed_mps: 1.2536892656233047
      anchor_flight_fraction: 0.6096234684491584
      fault: null
      setting: 1M
      beta_deg: 89.74999999999999
      tau: 0.6191777812061683
    - label: 1M v 1.5 tau~0.500 beta 85.88 deg v~ 1.353 T 126 ms p 3 seed 101
      stance_s: 0.06499044146745711
      flight_s: 0.06107201307970426
      template_speed_mps: 1.4999999999996578
      anchor_speed_mps: 1.5738865561740951
      anchor_flight_fraction: 0.6167929209212034
      fault: null
      setting: 1M
      beta_deg: 85.88060910530263
      tau: 0.5
    - label: 1M v 1.5 tau~0.500 beta 85.88 deg v~ 1.353 T 126 ms p 3 seed 102
      stance_s: 0.06499044146745711
      flight_s: 0.06107201307970426
      template_speed_mps: 1.4999999999996578
      anchor_speed_mps: 1.584688220928621
      anchor_flight_fraction: 0.6071764989236028
      fault: null
      setting: 1M
      beta_deg: 85.88060910530263
      tau: 0.5
    - label: 1M v 1.5 tau~0.600 beta 87.97 deg v~ 1.366 T 134 ms p 4 seed 101
      stance_s: 0.06272571498661168
      flight_s: 0.0708875652335591
      template_speed_mps: 1.4999999999999998
      anchor_speed_mps: 1.4166725816163062
      anchor_flight_fraction: 0.6365374598953168
      fault: null
      setting: 1M
      beta_deg: 87.96794772072394
      tau: 0.6
    - label: 1M v 1.5 tau~0.600 beta 87.97 deg v~ 1.366 T 134 ms p 4 seed 102
      stance_s: 0.06272571498661168
      flight_s: 0.0708875652335591
      template_speed_mps: 1.4999999999999998
      anchor_speed_mps: 1.5920864313758527
      anchor_flight_fraction: 0.6331349239345356
      fault: null
      setting: 1M
      beta_deg: 87.96794772072394
      tau: 0.6
    - label: 1M v 1.5 tau~0.505 beta 86.00 deg v~ 1.354 T 127 ms p 3 seed 101
      stance_s: 0.06485493278802733
      flight_s: 0.061651023247672326
      template_speed_mps: 1.4999999999999354
      anchor_speed_mps: 1.4947431472555543
      anchor_flight_fraction: 0.5948421248385143
      fault: null
      setting: 1M
      beta_deg: 86.0
      tau: 0.5054947597304534
    - label: 1M v 1.5 tau~0.505 beta 86.00 deg v~ 1.354 T 127 ms p 3 seed 102
      stance_s: 0.06485493278802733
      flight_s: 0.061651023247672326
      template_speed_mps: 1.4999999999999354
      anchor_speed_mps: 1.5534645228043413
      anchor_flight_fraction: 0.6197449968087962
      fault: null
      setting: 1M
      beta_deg: 86.0
      tau: 0.5054947597304534
    - label: 1M v 1.5 tau~0.553 beta 87.00 deg v~ 1.360 T 130 ms p 4 seed 101
      stance_s: 0.06374838760958135
      flight_s: 0.0664159470293762
      template_speed_mps: 1.4999999999655913
      anchor_speed_mps: 1.625116087779118
      anchor_flight_fraction: 0.6165386612578669
      fault: null
      setting: 1M
      beta_deg: 87.0
      tau: 0.5525992021679185
    - label: 1M v 1.5 tau~0.553 beta 87.00 deg v~ 1.360 T 130 ms p 4 seed 102
      stance_s: 0.06374838760958135
      flight_s: 0.0664159470293762
      template_speed_mps: 1.4999999999655913
      anchor_speed_mps: 1.5398785128180725
      anchor_flight_fraction: 0.6145315432969226
      fault: null
      setting: 1M
      beta_deg: 87.0
      tau: 0.5525992021679185
    - label: 1M v 1.5 tau~0.652 beta 89.00 deg v~ 1.373 T 137 ms p 4 seed 101
      stance_s: 0.06168887642719395
      flight_s: 0.07550725580935456
      template_speed_mps: 1.4999999999904448
      anchor_speed_mps: 1.5795316575150666
      anchor_flight_fraction: 0.6465060950942201
      fault: null
      setting: 1M
      beta_deg: 89.0
      tau: 0.6524254067654064
    - label: 1M v 1.5 tau~0.652 beta 89.00 deg v~ 1.373 T 137 ms p 4 seed 102
      stance_s: 0.06168887642719395
      flight_s: 0.07550725580935456
      template_speed_mps: 1.4999999999904448
      anchor_speed_mps: 1.4565176683891363
      anchor_flight_fraction: 0.6300384958242018
      fault: null
      setting: 1M
      beta_deg: 89.0
      tau: 0.6524254067654064
    - label: 1M v 1.5 tau~0.665 beta 89.25 deg v~ 1.375 T 138 ms p 4 seed 101
      stance_s: 0.0614463049571489
      flight_s: 0.07660363657433097
      template_speed_mps: 1.4999999999930862
      anchor_speed_mps: 1.5527895126840783
      anchor_flight_fraction: 0.6610339957834258
      fault: null
      setting: 1M
      beta_deg: 89.25
      tau: 0.6654062966179771
    - label: 1M v 1.5 tau~0.665 beta 89.25 deg v~ 1.375 T 138 ms p 4 seed 102
      stance_s: 0.0614463049571489
      flight_s: 0.07660363657433097
      template_speed_mps: 1.4999999999930862
      anchor_speed_mps: 1.665609517318463
      anchor_flight_fraction: 0.6385958548540328
      fault: null
      setting: 1M
      beta_deg: 89.25
      tau: 0.6654062966179771
    - label: 1M v 1.5 tau~0.678 beta 89.50 deg v~ 1.377 T 139 ms p 4 seed 101
      stance_s: 0.06120718494782814
      flight_s: 0.07769122263767389
      template_speed_mps: 1.4999999999976474
      anchor_speed_mps: 1.619715223609508
      anchor_flight_fraction: 0.6392051196697737
      fault: null
      setting: 1M
      beta_deg: 89.49999999999999
      tau: 0.678493337556902
    - label: 1M v 1.5 tau~0.678 beta 89.50 deg v~ 1.377 T 139 ms p 4 seed 102
      stance_s: 0.06120718494782814
      flight_s: 0.07769122263767389
      template_speed_mps: 1.4999999999976474
      anchor_speed_mps: 1.5719957925126653
      anchor_flight_fraction: 0.6661219955118757
      fault: null
      setting: 1M
      beta_deg: 89.49999999999999
      tau: 0.678493337556902
    - label: 1M v 1.5 tau~0.692 beta 89.75 deg v~ 1.378 T 140 ms p 4 seed 101
      stance_s: 0.06097157758536199
      flight_s: 0.07877002433214805
      template_speed_mps: 1.4999999999998888
      anchor_speed_mps: 1.4295562841259184
      anchor_flight_fraction: 0.6252504921971188
      fault: null
      setting: 1M
      beta_deg: 89.74999999999999
      tau: 0.6916844543027252
    - label: 1M v 1.5 tau~0.692 beta 89.75 deg v~ 1.378 T 140 ms p 4 seed 102
      stance_s: 0.06097157758536199
      flight_s: 0.07877002433214805
      template_speed_mps: 1.4999999999998888
      anchor_speed_mps: 1.3301677657546718
      anchor_flight_fraction: 0.6313190053786313
      fault: null
      setting: 1M
      beta_deg: 89.74999999999999
      tau: 0.6916844543027252
    - label: 1M v 1.6 tau~0.500 beta 85.16 deg v~ 1.423 T 120 ms p 3 seed 101
      stance_s: 0.05972340552813796
      flight_s: 0.06061461745264901
      template_speed_mps: 1.5999999999978076
      anchor_speed_mps: 1.7174447469802514
      anchor_flight_fraction: 0.6151140376175303
      fault: null
      setting: 1M
      beta_deg: 85.15602394936887
      tau: 0.5
    - label: 1M v 1.6 tau~0.500 beta 85.16 deg v~ 1.423 T 120 ms p 3 seed 102
      stance_s: 0.05972340552813796
      flight_s: 0.06061461745264901
      template_speed_mps: 1.5999999999978076
      anchor_speed_mps: 1.6349653052962736
      anchor_flight_fraction: 0.6502704822868558
      fault: null
      setting: 1M
      beta_deg: 85.15602394936887
      tau: 0.5
    - label: 1M v 1.6 tau~0.600 beta 87.17 deg v~ 1.436 T 128 ms p 4 seed 101
      stance_s: 0.05793665658527859
      flight_s: 0.07047177388661299
      template_speed_mps: 1.5999999999985481
      anchor_speed_mps: 1.528344687228067
      anchor_flight_fraction: 0.6491084710610817
      fault: null
      setting: 1M
      beta_deg: 87.17464391517133
      tau: 0.6
    - label: 1M v 1.6 tau~0.600 beta 87.17 deg v~ 1.436 T 128 ms p 4 seed 102
      stance_s: 0.05793665658527859
      flight_s: 0.07047177388661299
      template_speed_mps: 1.5999999999985481
      anchor_speed_mps: 1.7096945039445448
      anchor_flight_fraction: 0.6371483192123868
      fault: null
      setting: 1M
      beta_deg: 87.17464391517133
      tau: 0.6
    - label: 1M v 1.6 tau~0.700 beta 89.02 deg v~ 1.448 T 135 ms p 4 seed 101
      stance_s: 0.056346987816780235
      flight_s: 0.07912027042660635
      template_speed_mps: 1.6000000000000003
      anchor_speed_mps: 1.6486155702453311
      anchor_flight_fraction: 0.6633053858064321
      fault: null
      setting: 1M
      beta_deg: 89.02382505806867
      tau: 0.7
    - label: 1M v 1.6 tau~0.700 beta 89.02 deg v~ 1.448 T 135 ms p 4 seed 102
      stance_s: 0.056346987816780235
      flight_s: 0.07912027042660635
      template_speed_mps: 1.6000000000000003
      anchor_speed_mps: 1.647944786169118
      anchor_flight_fraction: 0.6373210754897348
      fault: null
      setting: 1M
      beta_deg: 89.02382505806867
      tau: 0.7
    - label: 1M v 1.6 tau~0.541 beta 86.00 deg v~ 1.428 T 124 ms p 3 seed 101
      stance_s: 0.05897111270834174
      flight_s: 0.06478923404690061
      template_speed_mps: 1.5999999999585401
      anchor_speed_mps: 1.6938213886941662
      anchor_flight_fraction: 0.6319698814104767
      fault: null
      setting: 1M
      beta_deg: 86.0
      tau: 0.5406439258904019
    - label: 1M v 1.6 tau~0.541 beta 86.00 deg v~ 1.428 T 124 ms p 3 seed 102
      stance_s: 0.05897111270834174
      flight_s: 0.06478923404690061
      template_speed_mps: 1.5999999999585401
      anchor_speed_mps: 1.7140043333198691
      anchor_flight_fraction: 0.6393478770953523
      fault: null
      setting: 1M
      beta_deg: 86.0
      tau: 0.5406439258904019
    - label: 1M v 1.6 tau~0.591 beta 87.00 deg v~ 1.435 T 128 ms p 4 seed 101
      stance_s: 0.05808940616297076
      flight_s: 0.0696362363757982
      template_speed_mps: 1.5999999999995047
      anchor_speed_mps: 1.742725920154647
      anchor_flight_fraction: 0.6617988591204708
      fault: null
      setting: 1M
      beta_deg: 87.0
      tau: 0.5909695775260685
    - label: 1M v 1.6 tau~0.591 beta 87.00 deg v~ 1.435 T 128 ms p 4 seed 102
      stance_s: 0.05808940616297076
      flight_s: 0.0696362363757982
      template_speed_mps: 1.5999999999995047
      anchor_speed_mps: 1.6122919401976505
      anchor_flight_fraction: 0.6325630425859119
      fault: null
      setting: 1M
      beta_deg: 87.0
      tau: 0.5909695775260685
    - label: 1M v 1.6 tau~0.644 beta 88.00 deg v~ 1.441 T 132 ms p 4 seed 101
      stance_s: 0.057220460402378076
      flight_s: 0.07437663521247119
      template_speed_mps: 1.5999999999884529
      anchor_speed_mps: 1.675841082093209
      anchor_flight_fraction: 0.6529377298767415
      fault: null
      setting: 1M
      beta_deg: 88.0
      tau: 0.6436464744446271
    - label: 1M v 1.6 tau~0.644 beta 88.00 deg v~ 1.441 T 132 ms p 4 seed 102
      stance_s: 0.057220460402378076
      flight_s: 0.07437663521247119
      template_speed_mps: 1.5999999999884529
      anchor_speed_mps: 1.8287338709915875
      anchor_flight_fraction: 0.6622653539364225
      fault: null
      setting: 1M
      beta_deg: 88.0
      tau: 0.6436464744446271
    - label: 1M v 1.6 tau~0.713 beta 89.25 deg v~ 1.449 T 136 ms p 4 seed 101
      stance_s: 0.056156577660619295
      flight_s: 0.08015324989685439
      template_speed_mps: 1.5999999999998502
      anchor_speed_mps: 1.5511868113555618
      anchor_flight_fraction: 0.6519957082461822
      fault: null
      setting: 1M
      beta_deg: 89.25
      tau: 0.7127765603636986
    - label: 1M v 1.6 tau~0.713 beta 89.25 deg v~ 1.449 T 136 ms p 4 seed 102
      stance_s: 0.056156577660619295
      flight_s: 0.08015324989685439
      template_speed_mps: 1.5999999999998502
      anchor_speed_mps: 1.641297582610354
      anchor_flight_fraction: 0.6421969841924352
      fault: null
      setting: 1M
      beta_deg: 89.25
      tau: 0.7127765603636986
    - label: 1M v 1.6 tau~0.727 beta 89.50 deg v~ 1.451 T 137 ms p 4 seed 101
      stance_s: 0.05594729042471664
      flight_s: 0.08128874381870912
      template_speed_mps: 1.5999999999985983
      anchor_speed_mps: 1.8061190402753668
      anchor_flight_fraction: 0.6458487679689684
      fault: null
      setting: 1M
      beta_deg: 89.49999999999999
      tau: 0.7270355978031713
    - label: 1M v 1.6 tau~0.727 beta 89.50 deg v~ 1.451 T 137 ms p 4 seed 102
      stance_s: 0.05594729042471664
      flight_s: 0.08128874381870912
      template_speed_mps: 1.5999999999985983
      anchor_speed_mps: 1.7250009164411413
      anchor_flight_fraction: 0.648829619602245
      fault: null
      setting: 1M
      beta_deg: 89.49999999999999
      tau: 0.7270355978031713
    - label: 1M v 1.6 tau~0.741 beta 89.75 deg v~ 1.453 T 138 ms p 4 seed 101
      stance_s: 0.055739301175521005
      flight_s: 0.08241761624149858
      template_speed_mps: 1.599999999996925
      anchor_speed_mps: 1.3846176274614994
      anchor_flight_fraction: 0.641371881282924
      fault: null
      setting: 1M
      beta_deg: 89.74999999999999
      tau: 0.7414372680948182
    - label: 1M v 1.6 tau~0.741 beta 89.75 deg v~ 1.453 T 138 ms p 4 seed 102
      stance_s: 0.055739301175521005
      flight_s: 0.08241761624149858
      template_speed_mps: 1.599999999996925
      anchor_speed_mps: 1.7153640119717808
      anchor_flight_fraction: 0.6665331646327515
      fault: null
      setting: 1M
      beta_deg: 89.74999999999999
      tau: 0.7414372680948182
    - label: 1M v 1.9 tau~0.600 beta 85.65 deg v~ 1.659 T 116 ms p 3 seed 101
      stance_s: 0.04827816088441146
      flight_s: 0.06734824709915285
      template_speed_mps: 1.8999999999879484
      anchor_speed_mps: 2.153323930704524
      anchor_flight_fraction: 0.6889505875980456
      fault: null
      setting: 1M
      beta_deg: 85.64972678957575
      tau: 0.6
    - label: 1M v 1.9 tau~0.600 beta 85.65 deg v~ 1.659 T 116 ms p 3 seed 102
      stance_s: 0.04827816088441146
      flight_s: 0.06734824709915285
      template_speed_mps: 1.8999999999879484
      anchor_speed_mps: 2.1095360204387474
      anchor_flight_fraction: 0.6632245701123597
      fault: null
      setting: 1M
      beta_deg: 85.64972678957575
      tau: 0.6
    - label: 1M v 1.9 tau~0.700 beta 87.39 deg v~ 1.669 T 124 ms p 4 seed 101
      stance_s: 0.04746423497255746
      flight_s: 0.07627640213489068
      template_speed_mps: 1.8999999999894446
      anchor_speed_mps: 1.865349682455391
      anchor_flight_fraction: 0.6903195438582159
      fault: null
      setting: 1M
      beta_deg: 87.38544937196835
      tau: 0.7
    - label: 1M v 1.9 tau~0.700 beta 87.39 deg v~ 1.669 T 124 ms p 4 seed 102
      stance_s: 0.04746423497255746
      flight_s: 0.07627640213489068
      template_speed_mps: 1.8999999999894446
      anchor_speed_mps: 1.8286057025253037
      anchor_flight_fraction: 0.6172204441250003
      fault: null
      setting: 1M
      beta_deg: 87.38544937196835
      tau: 0.7
    - label: 1M v 1.9 tau~0.800 beta 88.97 deg v~ 1.679 T 131 ms p 4 seed 101
      stance_s: 0.046639881038006384
      flight_s: 0.08433367096899091
      template_speed_mps: 1.8999999999999995
      anchor_speed_mps: 1.9930360763606982
      anchor_flight_fraction: 0.677877012169841
      fault: null
      setting: 1M
      beta_deg: 88.96852029997508
      tau: 0.8
    - label: 1M v 1.9 tau~0.800 beta 88.97 deg v~ 1.679 T 131 ms p 4 seed 102
      stance_s: 0.046639881038006384
      flight_s: 0.08433367096899091
      template_speed_mps: 1.8999999999999995
      anchor_speed_mps: 2.0897576116861405
      anchor_flight_fraction: 0.6817230136694119
      fault: null
      setting: 1M
      beta_deg: 88.96852029997508
      tau: 0.8
    - label: 1M v 1.9 tau~0.619 beta 86.00 deg v~ 1.661 T 117 ms p 4 seed 101
      stance_s: 0.048122437873993805
      flight_s: 0.06915659298208549
      template_speed_mps: 1.8999999999959831
      anchor_speed_mps: 2.004625130523929
      anchor_flight_fraction: 0.6669075688441402
      fault: null
      setting: 1M
      beta_deg: 86.0
      tau: 0.6193909065416833
    - label: 1M v 1.9 tau~0.619 beta 86.00 deg v~ 1.661 T 117 ms p 4 seed 102
      stance_s: 0.048122437873993805
      flight_s: 0.06915659298208549
      template_speed_mps: 1.8999999999959831
      anchor_speed_mps: 2.108480600559075
      anchor_flight_fraction: 0.6873096698895834
      fault: null
      setting: 1M
      beta_deg: 86.0
      tau: 0.6193909065416833
    - label: 1M v 1.9 tau~0.677 beta 87.00 deg v~ 1.667 T 122 ms p 4 seed 101
      stance_s: 0.04765378205618085
      flight_s: 0.0743013357419699
      template_speed_mps: 1.8999999999941115
      anchor_speed_mps: 2.180266506521635
      anchor_flight_fraction: 0.7024139047205742
      fault: null
      setting: 1M
      beta_deg: 87.0
      tau: 0.6769382571518544
    - label: 1M v 1.9 tau~0.677 beta 87.00 deg v~ 1.667 T 122 ms p 4 seed 102
      stance_s: 0.04765378205618085
      flight_s: 0.0743013357419699
      template_speed_mps: 1.8999999999941115
      anchor_speed_mps: 1.9078220486475819
      anchor_flight_fraction: 0.670056917087404
      fault: null
      setting: 1M
      beta_deg: 87.0
      tau: 0.6769382571518544
    - label: 1M v 1.9 tau~0.738 beta 88.00 deg v~ 1.673 T 127 ms p 4 seed 101
      stance_s: 0.047152590634831126
      flight_s: 0.0794151369630704
      template_speed_mps: 1.8999999999941213
      anchor_speed_mps: 2.010437166089063
      anchor_flight_fraction: 0.6892130791818437
      fault: null
      setting: 1M
      beta_deg: 88.0
      tau: 0.7378015913536377
    - label: 1M v 1.9 tau~0.738 beta 88.00 deg v~ 1.673 T 127 ms p 4 seed 102
      stance_s: 0.047152590634831126
      flight_s: 0.0794151369630704
      template_speed_mps: 1.8999999999941213
      anchor_speed_mps: 2.013879847679841
      anchor_flight_fraction: 0.6753820407341328
      fault: null
      setting: 1M
      beta_deg: 88.0
      tau: 0.7378015913536377
    - label: 1M v 1.9 tau~0.819 beta 89.25 deg v~ 1.681 T 132 ms p 6 seed 101
      stance_s: 0.04648635359230344
      flight_s: 0.08575619634763336
      template_speed_mps: 1.8999999999996644
      anchor_speed_mps: 2.1609429412318284
      anchor_flight_fraction: 0.67265085830467
      fault: null
      setting: 1M
      beta_deg: 89.25
      tau: 0.8186889390029877
    - label: 1M v 1.9 tau~0.819 beta 89.25 deg v~ 1.681 T 132 ms p 6 seed 102
      stance_s: 0.04648635359230344
      flight_s: 0.08575619634763336
      template_speed_mps: 1.8999999999996644
      anchor_speed_mps: 2.0451490348669137
      anchor_flight_fraction: 0.7318617738891855
      fault: null
      setting: 1M
      beta_deg: 89.25
      tau: 0.8186889390029877
    - label: 1M v 1.9 tau~0.836 beta 89.50 deg v~ 1.682 T 133 ms p 6 seed 101
      stance_s: 0.04634842023612603
      flight_s: 0.08701686465117976
      template_speed_mps: 1.8999999999983828
      anchor_speed_mps: 2.057920279851605
      anchor_flight_fraction: 0.6624198980190933
      fault: null
      setting: 1M
      beta_deg: 89.49999999999999
      tau: 0.8355220122254595
    - label: 1M v 1.9 tau~0.836 beta 89.50 deg v~ 1.682 T 133 ms p 6 seed 102
      stance_s: 0.04634842023612603
      flight_s: 0.08701686465117976
      template_speed_mps: 1.8999999999983828
      anchor_speed_mps: 1.767833938605877
      anchor_flight_fraction: 0.6416342038122684
      fault: null
      setting: 1M
      beta_deg: 89.49999999999999
      tau: 0.8355220122254595
    - label: 1M v 1.9 tau~0.853 beta 89.75 deg v~ 1.684 T 134 ms p 6 seed 101
      stance_s: 0.046209068802357395
      flight_s: 0.08827486119794478
      template_speed_mps: 1.899999999997888
      anchor_speed_mps: 2.069181854199879
      anchor_flight_fraction: 0.6844820077915128
      fault: null
      setting: 1M
      beta_deg: 89.74999999999999
      tau: 0.8525768836625216
    - label: 1M v 1.9 tau~0.853 beta 89.75 deg v~ 1.684 T 134 ms p 6 seed 102
      stance_s: 0.046209068802357395
      flight_s: 0.08827486119794478
      template_speed_mps: 1.899999999997888
      anchor_speed_mps: 1.6004460255562438
      anchor_flight_fraction: 0.6421860359768632
      fault: null
      setting: 1M
      beta_deg: 89.74999999999999
      tau: 0.8525768836625216
    - label: 1M v 2 tau~0.600 beta 85.25 deg v~ 1.736 T 112 ms p 3 seed 101
      stance_s: 0.045775416495103555
      flight_s: 0.06597550667552643
      template_speed_mps: 1.999999999992991
      anchor_speed_mps: 1.8479257499266932
      anchor_flight_fraction: 0.7395414936254145
      fault: null
      setting: 1M
      beta_deg: 85.25163128615996
      tau: 0.6
    - label: 1M v 2 tau~0.600 beta 85.25 deg v~ 1.736 T 112 ms p 3 seed 102
      stance_s: 0.045775416495103555
      flight_s: 0.06597550667552643
      template_speed_mps: 1.999999999992991
      anchor_speed_mps: 2.1218944663344046
      anchor_flight_fraction: 0.6841680957519048
      fault: null
      setting: 1M
      beta_deg: 85.25163128615996
      tau: 0.6
    - label: 1M v 2 tau~0.700 beta 86.97 deg v~ 1.746 T 120 ms p 4 seed 101
      stance_s: 0.045163751038087105
      flight_s: 0.0749625372816197
      template_speed_mps: 1.9999999999999998
      anchor_speed_mps: 1.886572784945311
      anchor_flight_fraction: 0.6858759210389481
      fault: null
      setting: 1M
      beta_deg: 86.97073900827803
      tau: 0.7
    - label: 1M v 2 tau~0.700 beta 86.97 deg v~ 1.746 T 120 ms p 4 seed 102
      stance_s: 0.045163751038087105
      flight_s: 0.0749625372816197
      template_speed_mps: 1.9999999999999998
      anchor_speed_mps: 2.205273151544145
      anchor_flight_fraction: 0.7036467904657046
      fault: null
      setting: 1M
      beta_deg: 86.97073900827803
      tau: 0.7
    - label: 1M v 2 tau~0.800 beta 88.53 deg v~ 1.755 T 128 ms p 4 seed 101
      stance_s: 0.04450625462855654
      flight_s: 0.08310462879099201
      template_speed_mps: 1.999999999991341
      anchor_speed_mps: 1.9714528737129962
      anchor_flight_fraction: 0.6648615470165898
      fault: null
      setting: 1M
      beta_deg: 88.5328978983548
      tau: 0.8
    - label: 1M v 2 tau~0.800 beta 88.53 deg v~ 1.755 T 128 ms p 4 seed 102
      stance_s: 0.04450625462855654
      flight_s: 0.08310462879099201
      template_speed_mps: 1.999999999991341
      anchor_speed_mps: 2.1320263962395276
      anchor_flight_fraction: 0.6783800100961737
      fault: null
      setting: 1M
      beta_deg: 88.5328978983548
      tau: 0.8
    - label: 1M v 2 tau~0.642 beta 86.00 deg v~ 1.741 T 115 ms p 4 seed 101
      stance_s: 0.045524736697925824
      flight_s: 0.06988915048291316
      template_speed_mps: 1.9999999999754212
      anchor_speed_mps: 2.0329979690019933
      anchor_flight_fraction: 0.6690988521261296
      fault: null
      setting: 1M
      beta_deg: 86.0
      tau: 0.6422763756196834
    - label: 1M v 2 tau~0.642 beta 86.00 deg v~ 1.741 T 115 ms p 4 seed 102
      stance_s: 0.045524736697925824
      flight_s: 0.06988915048291316
      template_speed_mps: 1.9999999999754212
      anchor_speed_mps: 2.1861757677198272
      anchor_flight_fraction: 0.7046887991542676
      fault: null
      setting: 1M
      beta_deg: 86.0
      tau: 0.6422763756196834
    - label: 1M v 2 tau~0.765 beta 88.00 deg v~ 1.752 T 125 ms p 4 seed 101
      stance_s: 0.044740465119539656
      flight_s: 0.08033135990470652
      template_speed_mps: 1.9999999999945224
      anchor_speed_mps: 2.214903671193963
      anchor_flight_fraction: 0.6973448504559265
      fault: null
      setting: 1M
      beta_deg: 88.0
      tau: 0.7648787604612315
    - label: 1M v 2 tau~0.765 beta 88.00 deg v~ 1.752 T 125 ms p 4 seed 102
      stance_s: 0.044740465119539656
      flight_s: 0.08033135990470652
      template_speed_mps: 1.9999999999945224
      anchor_speed_mps: 2.1378447638464313
      anchor_flight_fraction: 0.724236316866951
      fault: null
      setting: 1M
      beta_deg: 88.0
      tau: 0.7648787604612315
    - label: 1M v 2 tau~0.832 beta 89.00 deg v~ 1.758 T 130 ms p 6 seed 101
      stance_s: 0.04429311178065671
      flight_s: 0.08553096230513126
      template_speed_mps: 1.9999999999984601
      anchor_speed_mps: 2.2633417410999273
      anchor_flight_fraction: 0.6998709585994074
      fault: null
      setting: 1M
      beta_deg: 89.0
      tau: 0.8316636276224353
    - label: 1M v 2 tau~0.832 beta 89.00 deg v~ 1.758 T 130 ms p 6 seed 102
      stance_s: 0.04429311178065671
      flight_s: 0.08553096230513126
      template_speed_mps: 1.9999999999984601
      anchor_speed_mps: 2.02036230701875
      anchor_flight_fraction: 0.6684425522411395
      fault: null
      setting: 1M
      beta_deg: 89.0
      tau: 0.8316636276224353
    - label: 1M v 2 tau~0.849 beta 89.25 deg v~ 1.760 T 131 ms p 6 seed 101
      stance_s: 0.04417616293364963
      flight_s: 0.08682763023823585
      template_speed_mps: 1.999999999997411
      anchor_speed_mps: 2.0994749618674318
      anchor_flight_fraction: 0.6949714929994106
      fault: null
      setting: 1M
      beta_deg: 89.25
      tau: 0.8489524762301246
    - label: 1M v 2 tau~0.849 beta 89.25 deg v~ 1.760 T 131 ms p 6 seed 102
      stance_s: 0.04417616293364963
      flight_s: 0.08682763023823585
      template_speed_mps: 1.999999999997411
      anchor_speed_mps: 1.4835970604199666
      anchor_flight_fraction: 0.6330086210843707
      fault: null
      setting: 1M
      beta_deg: 89.25
      tau: 0.8489524762301246
    - label: 1M v 2 tau~0.866 beta 89.50 deg v~ 1.761 T 132 ms p 6 seed 101
      stance_s: 0.04405728814822991
      flight_s: 0.08812283749462609
      template_speed_mps: 1.9999999999984617
      anchor_speed_mps: 2.141118824276029
      anchor_flight_fraction: 0.6881230134895086
      fault: null
      setting: 1M
      beta_deg: 89.49999999999999
      tau: 0.8664823379040997
    - label: 1M v 2 tau~0.866 beta 89.50 deg v~ 1.761 T 132 ms p 6 seed 102
      stance_s: 0.04405728814822991
      flight_s: 0.08812283749462609
      template_speed_mps: 1.9999999999984617
      anchor_speed_mps: 1.6783237606698669
      anchor_flight_fraction: 0.6496393976541698
      fault: null
      setting: 1M
      beta_deg: 89.49999999999999
      tau: 0.8664823379040997
    - label: 1M v 2 tau~0.884 beta 89.75 deg v~ 1.763 T 133 ms p 6 seed 101
      stance_s: 0.04393654676767177
      flight_s: 0.08941650356433649
      template_speed_mps: 1.9999999999998208
      anchor_speed_mps: 2.010756613176117
      anchor_flight_fraction: 0.6697992868596329
      fault: null
      setting: 1M
      beta_deg: 89.74999999999999
      tau: 0.8842551812863995
    - label: 1M v 2 tau~0.884 beta 89.75 deg v~ 1.763 T 133 ms p 6 seed 102
      stance_s: 0.04393654676767177
      flight_s: 0.08941650356433649
      template_speed_mps: 1.9999999999998208
      anchor_speed_mps: 1.902289693088964
      anchor_flight_fraction: 0.6900984606849594
      fault: null
      setting: 1M
      beta_deg: 89.74999999999999
      tau: 0.8842551812863995
    - label: 1M v 2.1 tau~0.700 beta 86.59 deg v~ 1.823 T 117 ms p 4 seed 101
      stance_s: 0.0430520955545491
      flight_s: 0.0735329696957782
      template_speed_mps: 2.099999999989301
      anchor_speed_mps: 2.4243058914218554
      anchor_flight_fraction: 0.7188891300454658
      fault: null
      setting: 1M
      beta_deg: 86.58603906203379
      tau: 0.7
    - label: 1M v 2.1 tau~0.700 beta 86.59 deg v~ 1.823 T 117 ms p 4 seed 102
      stance_s: 0.0430520955545491
      flight_s: 0.0735329696957782
      template_speed_mps: 2.099999999989301
      anchor_speed_mps: 2.1462394587595326
      anchor_flight_fraction: 0.7382693559272349
      fault: null
      setting: 1M
      beta_deg: 86.58603906203379
      tau: 0.7
    - label: 1M v 2.1 tau~0.800 beta 88.13 deg v~ 1.832 T 124 ms p 4 seed 101
      stance_s: 0.042545273311605486
      flight_s: 0.0817402939318947
      template_speed_mps: 2.099999999999488
      anchor_speed_mps: 2.1195774980248294
      anchor_flight_fraction: 0.7014154818527351
      fault: null
      setting: 1M
      beta_deg: 88.13345359055344
      tau: 0.8
    - label: 1M v 2.1 tau~0.800 beta 88.13 deg v~ 1.832 T 124 ms p 4 seed 102
      stance_s: 0.042545273311605486
      flight_s: 0.0817402939318947
      template_speed_mps: 2.099999999999488
      anchor_speed_mps: 2.038642816995405
      anchor_flight_fraction: 0.6484122227226143
      fault: null
      setting: 1M
      beta_deg: 88.13345359055344
      tau: 0.8
    - label: 1M v 2.1 tau~0.900 beta 89.55 deg v~ 1.841 T 131 ms p 6 seed 101
      stance_s: 0.0419963003540041
      flight_s: 0.08926533127130958
      template_speed_mps: 2.0999999999999983
      anchor_speed_mps: 2.167025541798168
      anchor_flight_fraction: 0.6751830376476299
      fault: null
      setting: 1M
      beta_deg: 89.55153539225809
      tau: 0.9
    - label: 1M v 2.1 tau~0.900 beta 89.55 deg v~ 1.841 T 131 ms p 6 seed 102
      stance_s: 0.0419963003540041
      flight_s: 0.08926533127130958
      template_speed_mps: 2.0999999999999983
      anchor_speed_mps: 2.050414322367877
      anchor_flight_fraction: 0.6976636851863885
      fault: null
      setting: 1M
      beta_deg: 89.55153539225809
      tau: 0.9
    - label: 1M v 2.1 tau~0.664 beta 86.00 deg v~ 1.820 T 114 ms p 4 seed 101
      stance_s: 0.0432162828034208
      flight_s: 0.07043096398913067
      template_speed_mps: 2.099999999980827
      anchor_speed_mps: 2.3716256174595425
      anchor_flight_fraction: 0.7007004205673748
      fault: null
      setting: 1M
      beta_deg: 86.0
      tau: 0.6644980834562133
    - label: 1M v 2.1 tau~0.664 beta 86.00 deg v~ 1.820 T 114 ms p 4 seed 102
      stance_s: 0.0432162828034208
      flight_s: 0.07043096398913067
      template_speed_mps: 2.099999999980827
      anchor_speed_mps: 2.1810511501214225
      anchor_flight_fraction: 0.7914673123581915
      fault: null
      setting: 1M
      beta_deg: 86.0
      tau: 0.6644980834562133
    - label: 1M v 2.1 tau~0.726 beta 87.00 deg v~ 1.826 T 119 ms p 4 seed 101
      stance_s: 0.04292664879552784
      flight_s: 0.07572680137795536
      template_speed_mps: 2.099999999997068
      anchor_speed_mps: 2.200649167437333
      anchor_flight_fraction: 0.6848262377945672
      fault: null
      setting: 1M
      beta_deg: 87.0
      tau: 0.7258504339487512
    - label: 1M v 2.1 tau~0.726 beta 87.00 deg v~ 1.826 T 119 ms p 4 seed 102
      stance_s: 0.04292664879552784
      flight_s: 0.07572680137795536
      template_speed_mps: 2.099999999997068
      anchor_speed_mps: 2.0120864777536207
      anchor_flight_fraction: 0.6806818054828195
      fault: null
      setting: 1M
      beta_deg: 87.0
      tau: 0.7258504339487512
    - label: 1M v 2.1 tau~0.791 beta 88.00 deg v~ 1.831 T 124 ms p 4 seed 101
      stance_s: 0.04259294823138464
      flight_s: 0.08103197993788819
      template_speed_mps: 2.0999999999999077
      anchor_speed_mps: 2.2244678044981505
      anchor_flight_fraction: 0.7008385745064303
      fault: null
      setting: 1M
      beta_deg: 88.0
      tau: 0.7910083581528956
    - label: 1M v 2.1 tau~0.791 beta 88.00 deg v~ 1.831 T 124 ms p 4 seed 102
      stance_s: 0.04259294823138464
      flight_s: 0.08103197993788819
      template_speed_mps: 2.0999999999999077
      anchor_speed_mps: 2.320022495971854
      anchor_flight_fraction: 0.6729602354235245
      fault: null
      setting: 1M
      beta_deg: 88.0
      tau: 0.7910083581528956
    - label: 1M v 2.1 tau~0.860 beta 89.00 deg v~ 1.837 T 129 ms p 6 seed 101
      stance_s: 0.04221873572161057
      flight_s: 0.0863394458699633
      template_speed_mps: 2.0999999999976136
      anchor_speed_mps: 1.7002326747086198
      anchor_flight_fraction: 0.6747511796024014
      fault: null
      setting: 1M
      beta_deg: 89.0
      tau: 0.8601265657685404
    - label: 1M v 2.1 tau~0.860 beta 89.00 deg v~ 1.837 T 129 ms p 6 seed 102
      stance_s: 0.04221873572161057
      flight_s: 0.0863394458699633
      template_speed_mps: 2.0999999999976136
      anchor_speed_mps: 2.1055173600990664
      anchor_flight_fraction: 0.6258550922371423
      fault: null
      setting: 1M
      beta_deg: 89.0
      tau: 0.8601265657685404
    - label: 1M v 2.1 tau~0.878 beta 89.25 deg v~ 1.839 T 130 ms p 6 seed 101
      stance_s: 0.04211926780230187
      flight_s: 0.08766590809020852
      template_speed_mps: 2.099999999999404
      anchor_speed_mps: 2.243020417340441
      anchor_flight_fraction: 0.6795918930496295
      fault: null
      setting: 1M
      beta_deg: 89.25
      tau: 0.8780435042480057
    - label: 1M v 2.1 tau~0.878 beta 89.25 deg v~ 1.839 T 130 ms p 6 seed 102
      stance_s: 0.04211926780230187
      flight_s: 0.08766590809020852
      template_speed_mps: 2.099999999999404
      anchor_speed_mps: 2.2069326802994986
      anchor_flight_fraction: 0.6575664210452875
      fault: null
      setting: 1M
      beta_deg: 89.25
      tau: 0.8780435042480057
    - label: 1M v 2.1 tau~0.896 beta 89.50 deg v~ 1.840 T 131 ms p 6 seed 101
      stance_s: 0.04201754491421155
      flight_s: 0.08899201734541447
      template_speed_mps: 2.099999999999996
      anchor_speed_mps: 2.0312117482915424
      anchor_flight_fraction: 0.669292396347235
      fault: null
      setting: 1M
      beta_deg: 89.49999999999999
      tau: 0.8962204280992562
    - label: 1M v 2.1 tau~0.896 beta 89.50 deg v~ 1.840 T 131 ms p 6 seed 102
      stance_s: 0.04201754491421155
      flight_s: 0.08899201734541447
      template_speed_mps: 2.099999999999996
      anchor_speed_mps: 2.091755051936385
      anchor_flight_fraction: 0.7310590433211022
      fault: null
      setting: 1M
      beta_deg: 89.49999999999999
      tau: 0.8962204280992562
    - label: 1M v 2.1 tau~0.915 beta 89.75 deg v~ 1.842 T 132 ms p 6 seed 101
      stance_s: 0.04191362275373637
      flight_s: 0.09031768174920635
      template_speed_mps: 2.099999999999934
      anchor_speed_mps: 1.9474494106170883
      anchor_flight_fraction: 0.7172169428480988
      fault: null
      setting: 1M
      beta_deg: 89.74999999999999
      tau: 0.9146598704165241
    - label: 1M v 2.1 tau~0.915 beta 89.75 deg v~ 1.842 T 132 ms p 6 seed 102
      stance_s: 0.04191362275373637
      flight_s: 0.09031768174920635
      template_speed_mps: 2.099999999999934
      anchor_speed_mps: 2.0435574267431775
      anchor_flight_fraction: 0.7098786762834388
      fault: null
      setting: 1M
      beta_deg: 89.74999999999999
      tau: 0.9146598704165241
  1M:
    format: tdrslip-anchor-1
    speed_ratio:
      features:
      - T_s
      - T_f
      - v
      - beta
      - tau
      coef:
      - 0.5181243905634931
      - 15.92155746672433
      - 52.46784552988928
      - 0.8690091161712387
      - -0.03583239194313333
      - -3.9038378844268693
      residual_sd: 0.06920719217592354
      cov:
      - - 1007.2458215615619
        - 2722.130750898788
        - 4320.62828436281
        - 28.348087011038253
        - -17.03129246274838
        - -44.50129962855544
      - - 2722.1307510846923
        - 63637.74842073744
        - 124484.96027405202
        - 2268.933694574019
        - -167.19302613107314
        - -7010.037343927397
      - - 4320.628284749864
        - 124484.96027433709
        - 253901.84147726046
        - 4575.421170207547
        - -319.2724202018992
        - -14738.409977450585
      - - 28.34808701837601
        - 2268.9336945888012
        - 4575.421170227076
        - 86.85762869305975
        - -5.222631676972692
        - -274.8404501192705
      - - -17.03129246315387
        - -167.19302612903883
        - -319.272420197042
        - -5.222631676860153
        - 0.5501021603223406
        - 15.850532421669552
      - - -44.50129965246809
        - -7010.037343986578
        - -14738.40997753714
        - -274.8404501197049
        - 15.850532422060306
        - 905.6305048232009
      loo_sd:
        ? ''
        : 0.07339777137458929
        T_s+T_f: 0.07227179913158731
        T_s+T_f+v: 0.07106159048944541
        T_s+T_f+v+beta+tau: 0.07072971396146471
    flight_fraction:
      coef:
      - 0.8714639571723499
      - -3.081463007247847
      - -0.6095795841687492
      residual_sd: 0.023359589660267324
    stance_range_s:
    - 0.04191362275373637
    - 0.07491177906538138
    flight_range_s:
    - 0.05523473191479683
    - 0.09031768174920635
    samples:
    - label: 1M v 1.4 tau~0.500 beta 87.09 deg v~ 1.291 T 134 ms p 4 seed 101
      stance_s: 0.07326043793195204
      flight_s: 0.06047827871600622
      template_speed_mps: 1.4000000000004338
      anchor_speed_mps: 1.4116978628272734
      anchor_flight_fraction: 0.6267692560686225
      fault: null
      setting: 1M
      beta_deg: 87.08895738206485
      tau: 0.5
    - label: 1M v 1.4 tau~0.500 beta 87.09 deg v~ 1.291 T 134 ms p 4 seed 102
      stance_s: 0.07326043793195204
      flight_s: 0.06047827871600622
      template_speed_mps: 1.4000000000004338
      anchor_speed_mps: 1.377711461545185
      anchor_flight_fraction: 0.6112262067131881
      fault: null
      setting: 1M
      beta_deg: 87.08895738206485
      tau: 0.5
    - label: 1M v 1.4 tau~0.600 beta 89.33 deg v~ 1.306 T 141 ms p 4 seed 101
      stance_s: 0.07045568621842979
      flight_s: 0.07035476931853728
      template_speed_mps: 1.4000000000000012
      anchor_speed_mps: 1.4354428233447807
      anchor_flight_fraction: 0.6196486081632198
      fault: null
      setting: 1M
      beta_deg: 89.32960090779501
      tau: 0.6
    - label: 1M v 1.4 tau~0.600 beta 89.33 deg v~ 1.306 T 141 ms p 4 seed 102
      stance_s: 0.07045568621842979
      flight_s: 0.07035476931853728
      template_speed_mps: 1.4000000000000012
      anchor_speed_mps: 1.4197416112225187
      anchor_flight_fraction: 0.6034331235175078
      fault: null
      setting: 1M
      beta_deg: 89.32960090779501
      tau: 0.6
    - label: 1M v 1.4 tau~0.453 beta 86.00 deg v~ 1.284 T 130 ms p 3 seed 101
      stance_s: 0.07491177906538138
      flight_s: 0.05523473191479683
      template_speed_mps: 1.3999999999999992
      anchor_speed_mps: 1.3112613812014604
      anchor_flight_fraction: 0.5821627260937079
      fault: null
      setting: 1M
      beta_deg: 86.0
      tau: 0.4532725642739277
    - label: 1M v 1.4 tau~0.453 beta 86.00 deg v~ 1.284 T 130 ms p 3 seed 102
      stance_s: 0.07491177906538138
      flight_s: 0.05523473191479683
      template_speed_mps: 1.3999999999999992
      anchor_speed_mps: 1.413636049086587
      anchor_flight_fraction: 0.583989176504466
      fault: null
      setting: 1M
      beta_deg: 86.0
      tau: 0.4532725642739277
    - label: 1M v 1.4 tau~0.496 beta 87.00 deg v~ 1.290 T 133 ms p 4 seed 101
      stance_s: 0.07338805658149958
      flight_s: 0.06006127431501077
      template_speed_mps: 1.4000000000009651
      anchor_speed_mps: 1.3729706158004342
      anchor_flight_fraction: 0.6263881303214298
      fault: null
      setting: 1M
      beta_deg: 87.0
      tau: 0.4961305018010683
    - label: 1M v 1.4 tau~0.496 beta 87.00 deg v~ 1.290 T 133 ms p 4 seed 102
      stance_s: 0.07338805658149958
      flight_s: 0.06006127431501077
      template_speed_mps: 1.4000000000009651
      anchor_speed_mps: 1.3886136460895229
      anchor_flight_fraction: 0.6119082207295862
      fault: null
      setting: 1M
      beta_deg: 87.0
      tau: 0.4961305018010683
    - label: 1M v 1.4 tau~0.540 beta 88.00 deg v~ 1.297 T 137 ms p 4 seed 101
      stance_s: 0.07202543856023114
      flight_s: 0.06463763373452178
      template_speed_mps: 1.4000000000000006
      anchor_speed_mps: 1.4366386800411526
      anchor_flight_fraction: 0.6201756451426627
      fault: null
      setting: 1M
      beta_deg: 88.0
      tau: 0.5401148967656204
    - label: 1M v 1.4 tau~0.540 beta 88.00 deg v~ 1.297 T 137 ms p 4 seed 102
      stance_s: 0.07202543856023114
      flight_s: 0.06463763373452178
      template_speed_mps: 1.4000000000000006
      anchor_speed_mps: 1.427649647593722
      anchor_flight_fraction: 0.6139067428261795
      fault: null
      setting: 1M
      beta_deg: 88.0
      tau: 0.5401148967656204
    - label: 1M v 1.4 tau~0.585 beta 89.00 deg v~ 1.304 T 140 ms p 4 seed 101
      stance_s: 0.07081894439559969
      flight_s: 0.06897600639892743
      template_speed_mps: 1.4000000000182862
      anchor_speed_mps: 1.4879343607309798
      anchor_flight_fraction: 0.6457696059168668
      fault: null
      setting: 1M
      beta_deg: 89.0
      tau: 0.585033051769327
    - label: 1M v 1.4 tau~0.585 beta 89.00 deg v~ 1.304 T 140 ms p 4 seed 102
      stance_s: 0.07081894439559969
      flight_s: 0.06897600639892743
      template_speed_mps: 1.4000000000182862
      anchor_speed_mps: 1.4162366251632468
      anchor_flight_fraction: 0.6183885705335055
      fault: null
      setting: 1M
      beta_deg: 89.0
      tau: 0.585033051769327
    - label: 1M v 1.4 tau~0.596 beta 89.25 deg v~ 1.306 T 141 ms p 4 seed 101
      stance_s: 0.0705418307818615
      flight_s: 0.07002410647387676
      template_speed_mps: 1.4000000000001698
      anchor_speed_mps: 1.3834507164776062
      anchor_flight_fraction: 0.6165368925521093
      fault: null
      setting: 1M
      beta_deg: 89.25
      tau: 0.5963792683101955
    - label: 1M v 1.4 tau~0.596 beta 89.25 deg v~ 1.306 T 141 ms p 4 seed 102
      stance_s: 0.0705418307818615
      flight_s: 0.07002410647387676
      template_speed_mps: 1.4000000000001698
      anchor_speed_mps: 1.4553075206238366
      anchor_flight_fraction: 0.6234682231435743
      fault: null
      setting: 1M
      beta_deg: 89.25
      tau: 0.5963792683101955
    - label: 1M v 1.4 tau~0.608 beta 89.50 deg v~ 1.307 T 141 ms p 4 seed 101
      stance_s: 0.07027470210580741
      flight_s: 0.07105764041966153
      template_speed_mps: 1.4000000000000965
      anchor_speed_mps: 1.4063264523920416
      anchor_flight_fraction: 0.6243115568096066
      fault: null
      setting: 1M
      beta_deg: 89.49999999999999
      tau: 0.6077626646024988
    - label: 1M v 1.4 tau~0.608 beta 89.50 deg v~ 1.307 T 141 ms p 4 seed 102
      stance_s: 0.07027470210580741
      flight_s: 0.07105764041966153
      template_speed_mps: 1.4000000000000965
      anchor_speed_mps: 1.4345882582024316
      anchor_flight_fraction: 0.6309322063060309
      fault: null
      setting: 1M
      beta_deg: 89.49999999999999
      tau: 0.6077626646024988
    - label: 1M v 1.4 tau~0.619 beta 89.75 deg v~ 1.309 T 142 ms p 4 seed 101
      stance_s: 0.07001770579816664
      flight_s: 0.07207656687927305
      template_speed_mps: 1.4000000000023887
      anchor_speed_mps: 1.433986891559613
      anchor_flight_fraction: 0.6308258407441825
      fault: null
      setting: 1M
      beta_deg: 89.74999999999999
      tau: 0.6191777812061683
    - label: 1M v 1.4 tau~0.619 beta 89.75 deg v~ 1.309 T 142 ms p 4 seed 102
      stance_s: 0.07001770579816664
      flight_s: 0.07207656687927305
      template_speed_mps: 1.4000000000023887
      anchor_speed_mps: 1.2536892656233047
      anchor_flight_fraction: 0.6096234684491584
      fault: null
      setting: 1M
      beta_deg: 89.74999999999999
      tau: 0.6191777812061683
    - label: 1M v 1.5 tau~0.500 beta 85.88 deg v~ 1.353 T 126 ms p 3 seed 101
      stance_s: 0.06499044146745711
      flight_s: 0.06107201307970426
      template_speed_mps: 1.4999999999996578
      anchor_speed_mps: 1.5738865561740951
      anchor_flight_fraction: 0.6167929209212034
      fault: null
      setting: 1M
      beta_deg: 85.88060910530263
      tau: 0.5
    - label: 1M v 1.5 tau~0.500 beta 85.88 deg v~ 1.353 T 126 ms p 3 seed 102
      stance_s: 0.06499044146745711
      flight_s: 0.06107201307970426
      template_speed_mps: 1.4999999999996578
      anchor_speed_mps: 1.584688220928621
      anchor_flight_fraction: 0.6071764989236028
      fault: null
      setting: 1M
      beta_deg: 85.88060910530263
      tau: 0.5
    - label: 1M v 1.5 tau~0.600 beta 87.97 deg v~ 1.366 T 134 ms p 4 seed 101
      stance_s: 0.06272571498661168
      flight_s: 0.0708875652335591
      template_speed_mps: 1.4999999999999998
      anchor_speed_mps: 1.4166725816163062
      anchor_flight_fraction: 0.6365374598953168
      fault: null
      setting: 1M
      beta_deg: 87.96794772072394
      tau: 0.6
    - label: 1M v 1.5 tau~0.600 beta 87.97 deg v~ 1.366 T 134 ms p 4 seed 102
      stance_s: 0.06272571498661168
      flight_s: 0.0708875652335591
      template_speed_mps: 1.4999999999999998
      anchor_speed_mps: 1.5920864313758527
      anchor_flight_fraction: 0.6331349239345356
      fault: null
      setting: 1M
      beta_deg: 87.96794772072394
      tau: 0.6
    - label: 1M v 1.5 tau~0.505 beta 86.00 deg v~ 1.354 T 127 ms p 3 seed 101
      stance_s: 0.06485493278802733
      flight_s: 0.061651023247672326
      template_speed_mps: 1.4999999999999354
      anchor_speed_mps: 1.4947431472555543
      anchor_flight_fraction: 0.5948421248385143
      fault: null
      setting: 1M
      beta_deg: 86.0
      tau: 0.5054947597304534
    - label: 1M v 1.5 tau~0.505 beta 86.00 deg v~ 1.354 T 127 ms p 3 seed 102
      stance_s: 0.06485493278802733
      flight_s: 0.061651023247672326
      template_speed_mps: 1.4999999999999354
      anchor_speed_mps: 1.5534645228043413
      anchor_flight_fraction: 0.6197449968087962
      fault: null
      setting: 1M
      beta_deg: 86.0
      tau: 0.5054947597304534
    - label: 1M v 1.5 tau~0.553 beta 87.00 deg v~ 1.360 T 130 ms p 4 seed 101
      stance_s: 0.06374838760958135
      flight_s: 0.0664159470293762
      template_speed_mps: 1.4999999999655913
      anchor_speed_mps: 1.625116087779118
      anchor_flight_fraction: 0.6165386612578669
      fault: null
      setting: 1M
      beta_deg: 87.0
      tau: 0.5525992021679185
    - label: 1M v 1.5 tau~0.553 beta 87.00 deg v~ 1.360 T 130 ms p 4 seed 102
      stance_s: 0.06374838760958135
      flight_s: 0.0664159470293762
      template_speed_mps: 1.4999999999655913
      anchor_speed_mps: 1.5398785128180725
      anchor_flight_fraction: 0.6145315432969226
      fault: null
      setting: 1M
      beta_deg: 87.0
      tau: 0.5525992021679185
    - label: 1M v 1.5 tau~0.652 beta 89.00 deg v~ 1.373 T 137 ms p 4 seed 101
      stance_s: 0.06168887642719395
      flight_s: 0.07550725580935456
      template_speed_mps: 1.4999999999904448
      anchor_speed_mps: 1.5795316575150666
      anchor_flight_fraction: 0.6465060950942201
      fault: null
      setting: 1M
      beta_deg: 89.0
      tau: 0.6524254067654064
    - label: 1M v 1.5 tau~0.652 beta 89.00 deg v~ 1.373 T 137 ms p 4 seed 102
      stance_s: 0.06168887642719395
      flight_s: 0.07550725580935456
      template_speed_mps: 1.4999999999904448
      anchor_speed_mps: 1.4565176683891363
      anchor_flight_fraction: 0.6300384958242018
      fault: null
      setting: 1M
      beta_deg: 89.0
      tau: 0.6524254067654064
    - label: 1M v 1.5 tau~0.665 beta 89.25 deg v~ 1.375 T 138 ms p 4 seed 101
      stance_s: 0.0614463049571489
      flight_s: 0.07660363657433097
      template_speed_mps: 1.4999999999930862
      anchor_speed_mps: 1.5527895126840783
      anchor_flight_fraction: 0.6610339957834258
      fault: null
      setting: 1M
      beta_deg: 89.25
      tau: 0.6654062966179771
    - label: 1M v 1.5 tau~0.665 beta 89.25 deg v~ 1.375 T 138 ms p 4 seed 102
      stance_s: 0.0614463049571489
      flight_s: 0.07660363657433097
      template_speed_mps: 1.4999999999930862
      anchor_speed_mps: 1.665609517318463
      anchor_flight_fraction: 0.6385958548540328
      fault: null
      setting: 1M
      beta_deg: 89.25
      tau: 0.6654062966179771
    - label: 1M v 1.5 tau~0.678 beta 89.50 deg v~ 1.377 T 139 ms p 4 seed 101
      stance_s: 0.06120718494782814
      flight_s: 0.07769122263767389
      template_speed_mps: 1.4999999999976474
      anchor_speed_mps: 1.619715223609508
      anchor_flight_fraction: 0.6392051196697737
      fault: null
      setting: 1M
      beta_deg: 89.49999999999999
      tau: 0.678493337556902
    - label: 1M v 1.5 tau~0.678 beta 89.50 deg v~ 1.377 T 139 ms p 4 seed 102
      stance_s: 0.06120718494782814
      flight_s: 0.07769122263767389
      template_speed_mps: 1.4999999999976474
      anchor_speed_mps: 1.5719957925126653
      anchor_flight_fraction: 0.6661219955118757
      fault: null
      setting: 1M
      beta_deg: 89.49999999999999
      tau: 0.678493337556902
    - label: 1M v 1.5 tau~0.692 beta 89.75 deg v~ 1.378 T 140 ms p 4 seed 101
      stance_s: 0.06097157758536199
      flight_s: 0.07877002433214805
      template_speed_mps: 1.4999999999998888
      anchor_speed_mps: 1.4295562841259184
      anchor_flight_fraction: 0.6252504921971188
      fault: null
      setting: 1M
      beta_deg: 89.74999999999999
      tau: 0.6916844543027252
    - label: 1M v 1.5 tau~0.692 beta 89.75 deg v~ 1.378 T 140 ms p 4 seed 102
      stance_s: 0.06097157758536199
      flight_s: 0.07877002433214805
      template_speed_mps: 1.4999999999998888
      anchor_speed_mps: 1.3301677657546718
      anchor_flight_fraction: 0.6313190053786313
      fault: null
      setting: 1M
      beta_deg: 89.74999999999999
      tau: 0.6916844543027252
    - label: 1M v 1.6 tau~0.500 beta 85.16 deg v~ 1.423 T 120 ms p 3 seed 101
      stance_s: 0.05972340552813796
      flight_s: 0.06061461745264901
      template_speed_mps: 1.5999999999978076
      anchor_speed_mps: 1.7174447469802514
      anchor_flight_fraction: 0.6151140376175303
      fault: null
      setting: 1M
      beta_deg: 85.15602394936887
      tau: 0.5
    - label: 1M v 1.6 tau~0.500 beta 85.16 deg v~ 1.423 T 120 ms p 3 seed 102
      stance_s: 0.05972340552813796
      flight_s: 0.06061461745264901
      template_speed_mps: 1.5999999999978076
      anchor_speed_mps: 1.6349653052962736
      anchor_flight_fraction: 0.6502704822868558
      fault: null
      setting: 1M
      beta_deg: 85.15602394936887
      tau: 0.5
    - label: 1M v 1.6 tau~0.600 beta 87.17 deg v~ 1.436 T 128 ms p 4 seed 101
      stance_s: 0.05793665658527859
      flight_s: 0.07047177388661299
      template_speed_mps: 1.5999999999985481
      anchor_speed_mps: 1.528344687228067
      anchor_flight_fraction: 0.6491084710610817
      fault: null
      setting: 1M
      beta_deg: 87.17464391517133
      tau: 0.6
    - label: 1M v 1.6 tau~0.600 beta 87.17 deg v~ 1.436 T 128 ms p 4 seed 102
      stance_s: 0.05793665658527859
      flight_s: 0.07047177388661299
      template_speed_mps: 1.5999999999985481
      anchor_speed_mps: 1.7096945039445448
      anchor_flight_fraction: 0.6371483192123868
      fault: null
      setting: 1M
      beta_deg: 87.17464391517133
      tau: 0.6
    - label: 1M v 1.6 tau~0.700 beta 89.02 deg v~ 1.448 T 135 ms p 4 seed 101
      stance_s: 0.056346987816780235
      flight_s: 0.07912027042660635
      template_speed_mps: 1.6000000000000003
      anchor_speed_mps: 1.6486155702453311
      anchor_flight_fraction: 0.6633053858064321
      fault: null
      setting: 1M
      beta_deg: 89.02382505806867
      tau: 0.7
    - label: 1M v 1.6 tau~0.700 beta 89.02 deg v~ 1.448 T 135 ms p 4 seed 102
      stance_s: 0.056346987816780235
      flight_s: 0.07912027042660635
      template_speed_mps: 1.6000000000000003
      anchor_speed_mps: 1.647944786169118
      anchor_flight_fraction: 0.6373210754897348
      fault: null
      setting: 1M
      beta_deg: 89.02382505806867
      tau: 0.7
    - label: 1M v 1.6 tau~0.541 beta 86.00 deg v~ 1.428 T 124 ms p 3 seed 101
      stance_s: 0.05897111270834174
      flight_s: 0.06478923404690061
      template_speed_mps: 1.5999999999585401
      anchor_speed_mps: 1.6938213886941662
      anchor_flight_fraction: 0.6319698814104767
      fault: null
      setting: 1M
      beta_deg: 86.0
      tau: 0.5406439258904019
    - label: 1M v 1.6 tau~0.541 beta 86.00 deg v~ 1.428 T 124 ms p 3 seed 102
      stance_s: 0.05897111270834174
      flight_s: 0.06478923404690061
      template_speed_mps: 1.5999999999585401
      anchor_speed_mps: 1.7140043333198691
      anchor_flight_fraction: 0.6393478770953523
      fault: null
      setting: 1M
      beta_deg: 86.0
      tau: 0.5406439258904019
    - label: 1M v 1.6 tau~0.591 beta 87.00 deg v~ 1.435 T 128 ms p 4 seed 101
      stance_s: 0.05808940616297076
      flight_s: 0.0696362363757982
      template_speed_mps: 1.5999999999995047
      anchor_speed_mps: 1.742725920154647
      anchor_flight_fraction: 0.6617988591204708
      fault: null
      setting: 1M
      beta_deg: 87.0
      tau: 0.5909695775260685
    - label: 1M v 1.6 tau~0.591 beta 87.00 deg v~ 1.435 T 128 ms p 4 seed 102
      stance_s: 0.05808940616297076
      flight_s: 0.0696362363757982
      template_speed_mps: 1.5999999999995047
      anchor_speed_mps: 1.6122919401976505
      anchor_flight_fraction: 0.6325630425859119
      fault: null
      setting: 1M
      beta_deg: 87.0
      tau: 0.5909695775260685
    - label: 1M v 1.6 tau~0.644 beta 88.00 deg v~ 1.441 T 132 ms p 4 seed 101
      stance_s: 0.057220460402378076
      flight_s: 0.07437663521247119
      template_speed_mps: 1.5999999999884529
      anchor_speed_mps: 1.675841082093209
      anchor_flight_fraction: 0.6529377298767415
      fault: null
      setting: 1M
      beta_deg: 88.0
      tau: 0.6436464744446271
    - label: 1M v 1.6 tau~0.644 beta 88.00 deg v~ 1.441 T 132 ms p 4 seed 102
      stance_s: 0.057220460402378076
      flight_s: 0.07437663521247119
      template_speed_mps: 1.5999999999884529
      anchor_speed_mps: 1.8287338709915875
      anchor_flight_fraction: 0.6622653539364225
      fault: null
      setting: 1M
      beta_deg: 88.0
      tau: 0.6436464744446271
    - label: 1M v 1.6 tau~0.713 beta 89.25 deg v~ 1.449 T 136 ms p 4 seed 101
      stance_s: 0.056156577660619295
      flight_s: 0.08015324989685439
      template_speed_mps: 1.5999999999998502
      anchor_speed_mps: 1.5511868113555618
      anchor_flight_fraction: 0.6519957082461822
      fault: null
      setting: 1M
      beta_deg: 89.25
      tau: 0.7127765603636986
    - label: 1M v 1.6 tau~0.713 beta 89.25 deg v~ 1.449 T 136 ms p 4 seed 102
      stance_s: 0.056156577660619295
      flight_s: 0.08015324989685439
      template_speed_mps: 1.5999999999998502
      anchor_speed_mps: 1.641297582610354
      anchor_flight_fraction: 0.6421969841924352
      fault: null
      setting: 1M
      beta_deg: 89.25
      tau: 0.7127765603636986
    - label: 1M v 1.6 tau~0.727 beta 89.50 deg v~ 1.451 T 137 ms p 4 seed 101
      stance_s: 0.05594729042471664
      flight_s: 0.08128874381870912
      template_speed_mps: 1.5999999999985983
      anchor_speed_mps: 1.8061190402753668
      anchor_flight_fraction: 0.6458487679689684
      fault: null
      setting: 1M
      beta_deg: 89.49999999999999
      tau: 0.7270355978031713
    - label: 1M v 1.6 tau~0.727 beta 89.50 deg v~ 1.451 T 137 ms p 4 seed 102
      stance_s: 0.05594729042471664
      flight_s: 0.08128874381870912
      template_speed_mps: 1.5999999999985983
      anchor_speed_mps: 1.7250009164411413
      anchor_flight_fraction: 0.648829619602245
      fault: null
      setting: 1M
      beta_deg: 89.49999999999999
      tau: 0.7270355978031713
    - label: 1M v 1.6 tau~0.741 beta 89.75 deg v~ 1.453 T 138 ms p 4 seed 101
      stance_s: 0.055739301175521005
      flight_s: 0.08241761624149858
      template_speed_mps: 1.599999999996925
      anchor_speed_mps: 1.3846176274614994
      anchor_flight_fraction: 0.641371881282924
      fault: null
      setting: 1M
      beta_deg: 89.74999999999999
      tau: 0.7414372680948182
    - label: 1M v 1.6 tau~0.741 beta 89.75 deg v~ 1.453 T 138 ms p 4 seed 102
      stance_s: 0.055739301175521005
      flight_s: 0.08241761624149858
      template_speed_mps: 1.599999999996925
      anchor_speed_mps: 1.7153640119717808
      anchor_flight_fraction: 0.6665331646327515
      fault: null
      setting: 1M
      beta_deg: 89.74999999999999
      tau: 0.7414372680948182
    - label: 1M v 1.9 tau~0.600 beta 85.65 deg v~ 1.659 T 116 ms p 3 seed 101
      stance_s: 0.04827816088441146
      flight_s: 0.06734824709915285
      template_speed_mps: 1.8999999999879484
      anchor_speed_mps: 2.153323930704524
      anchor_flight_fraction: 0.6889505875980456
      fault: null
      setting: 1M
      beta_deg: 85.64972678957575
      tau: 0.6
    - label: 1M v 1.9 tau~0.600 beta 85.65 deg v~ 1.659 T 116 ms p 3 seed 102
      stance_s: 0.04827816088441146
      flight_s: 0.06734824709915285
      template_speed_mps: 1.8999999999879484
      anchor_speed_mps: 2.1095360204387474
      anchor_flight_fraction: 0.6632245701123597
      fault: null
      setting: 1M
      beta_deg: 85.64972678957575
      tau: 0.6
    - label: 1M v 1.9 tau~0.700 beta 87.39 deg v~ 1.669 T 124 ms p 4 seed 101
      stance_s: 0.04746423497255746
      flight_s: 0.07627640213489068
      template_speed_mps: 1.8999999999894446
      anchor_speed_mps: 1.865349682455391
      anchor_flight_fraction: 0.6903195438582159
      fault: null
      setting: 1M
      beta_deg: 87.38544937196835
      tau: 0.7
    - label: 1M v 1.9 tau~0.700 beta 87.39 deg v~ 1.669 T 124 ms p 4 seed 102
      stance_s: 0.04746423497255746
      flight_s: 0.07627640213489068
      template_speed_mps: 1.8999999999894446
      anchor_speed_mps: 1.8286057025253037
      anchor_flight_fraction: 0.6172204441250003
      fault: null
      setting: 1M
      beta_deg: 87.38544937196835
      tau: 0.7
    - label: 1M v 1.9 tau~0.800 beta 88.97 deg v~ 1.679 T 131 ms p 4 seed 101
      stance_s: 0.046639881038006384
      flight_s: 0.08433367096899091
      template_speed_mps: 1.8999999999999995
      anchor_speed_mps: 1.9930360763606982
      anchor_flight_fraction: 0.677877012169841
      fault: null
      setting: 1M
      beta_deg: 88.96852029997508
      tau: 0.8
    - label: 1M v 1.9 tau~0.800 beta 88.97 deg v~ 1.679 T 131 ms p 4 seed 102
      stance_s: 0.046639881038006384
      flight_s: 0.08433367096899091
      template_speed_mps: 1.8999999999999995
      anchor_speed_mps: 2.0897576116861405
      anchor_flight_fraction: 0.6817230136694119
      fault: null
      setting: 1M
      beta_deg: 88.96852029997508
      tau: 0.8
    - label: 1M v 1.9 tau~0.619 beta 86.00 deg v~ 1.661 T 117 ms p 4 seed 101
      stance_s: 0.048122437873993805
      flight_s: 0.06915659298208549
      template_speed_mps: 1.8999999999959831
      anchor_speed_mps: 2.004625130523929
      anchor_flight_fraction: 0.6669075688441402
      fault: null
      setting: 1M
      beta_deg: 86.0
      tau: 0.6193909065416833
    - label: 1M v 1.9 tau~0.619 beta 86.00 deg v~ 1.661 T 117 ms p 4 seed 102
      stance_s: 0.048122437873993805
      flight_s: 0.06915659298208549
      template_speed_mps: 1.8999999999959831
      anchor_speed_mps: 2.108480600559075
      anchor_flight_fraction: 0.6873096698895834
      fault: null
      setting: 1M
      beta_deg: 86.0
      tau: 0.6193909065416833
    - label: 1M v 1.9 tau~0.677 beta 87.00 deg v~ 1.667 T 122 ms p 4 seed 101
      stance_s: 0.04765378205618085
      flight_s: 0.0743013357419699
      template_speed_mps: 1.8999999999941115
      anchor_speed_mps: 2.180266506521635
      anchor_flight_fraction: 0.7024139047205742
      fault: null
      setting: 1M
      beta_deg: 87.0
      tau: 0.6769382571518544
    - label: 1M v 1.9 tau~0.677 beta 87.00 deg v~ 1.667 T 122 ms p 4 seed 102
      stance_s: 0.04765378205618085
      flight_s: 0.0743013357419699
      template_speed_mps: 1.8999999999941115
      anchor_speed_mps: 1.9078220486475819
      anchor_flight_fraction: 0.670056917087404
      fault: null
      setting: 1M
      beta_deg: 87.0
      tau: 0.6769382571518544
    - label: 1M v 1.9 tau~0.738 beta 88.00 deg v~ 1.673 T 127 ms p 4 seed 101
      stance_s: 0.047152590634831126
      flight_s: 0.0794151369630704
      template_speed_mps: 1.8999999999941213
      anchor_speed_mps: 2.010437166089063
      anchor_flight_fraction: 0.6892130791818437
      fault: null
      setting: 1M
      beta_deg: 88.0
      tau: 0.7378015913536377
    - label: 1M v 1.9 tau~0.738 beta 88.00 deg v~ 1.673 T 127 ms p 4 seed 102
      stance_s: 0.047152590634831126
      flight_s: 0.0794151369630704
      template_speed_mps: 1.8999999999941213
      anchor_speed_mps: 2.013879847679841
      anchor_flight_fraction: 0.6753820407341328
      fault: null
      setting: 1M
      beta_deg: 88.0
      tau: 0.7378015913536377
    - label: 1M v 1.9 tau~0.819 beta 89.25 deg v~ 1.681 T 132 ms p 6 seed 101
      stance_s: 0.04648635359230344
      flight_s: 0.08575619634763336
      template_speed_mps: 1.8999999999996644
      anchor_speed_mps: 2.1609429412318284
      anchor_flight_fraction: 0.67265085830467
      fault: null
      setting: 1M
      beta_deg: 89.25
      tau: 0.8186889390029877
    - label: 1M v 1.9 tau~0.819 beta 89.25 deg v~ 1.681 T 132 ms p 6 seed 102
      stance_s: 0.04648635359230344
      flight_s: 0.08575619634763336
      template_speed_mps: 1.8999999999996644
      anchor_speed_mps: 2.0451490348669137
      anchor_flight_fraction: 0.7318617738891855
      fault: null
      setting: 1M
      beta_deg: 89.25
      tau: 0.8186889390029877
    - label: 1M v 1.9 tau~0.836 beta 89.50 deg v~ 1.682 T 133 ms p 6 seed 101
      stance_s: 0.04634842023612603
      flight_s: 0.08701686465117976
      template_speed_mps: 1.8999999999983828
      anchor_speed_mps: 2.057920279851605
      anchor_flight_fraction: 0.6624198980190933
      fault: null
      setting: 1M
      beta_deg: 89.49999999999999
      tau: 0.8355220122254595
    - label: 1M v 1.9 tau~0.836 beta 89.50 deg v~ 1.682 T 133 ms p 6 seed 102
      stance_s: 0.04634842023612603
      flight_s: 0.08701686465117976
      template_speed_mps: 1.8999999999983828
      anchor_speed_mps: 1.767833938605877
      anchor_flight_fraction: 0.6416342038122684
      fault: null
      setting: 1M
      beta_deg: 89.49999999999999
      tau: 0.8355220122254595
    - label: 1M v 1.9 tau~0.853 beta 89.75 deg v~ 1.684 T 134 ms p 6 seed 101
      stance_s: 0.046209068802357395
      flight_s: 0.08827486119794478
      template_speed_mps: 1.899999999997888
      anchor_speed_mps: 2.069181854199879
      anchor_flight_fraction: 0.6844820077915128
      fault: null
      setting: 1M
      beta_deg: 89.74999999999999
      tau: 0.8525768836625216
    - label: 1M v 1.9 tau~0.853 beta 89.75 deg v~ 1.684 T 134 ms p 6 seed 102
      stance_s: 0.046209068802357395
      flight_s: 0.08827486119794478
      template_speed_mps: 1.899999999997888
      anchor_speed_mps: 1.6004460255562438
      anchor_flight_fraction: 0.6421860359768632
      fault: null
      setting: 1M
      beta_deg: 89.74999999999999
      tau: 0.8525768836625216
    - label: 1M v 2 tau~0.600 beta 85.25 deg v~ 1.736 T 112 ms p 3 seed 101
      stance_s: 0.045775416495103555
      flight_s: 0.06597550667552643
      template_speed_mps: 1.999999999992991
      anchor_speed_mps: 1.8479257499266932
      anchor_flight_fraction: 0.7395414936254145
      fault: null
      setting: 1M
      beta_deg: 85.25163128615996
      tau: 0.6
    - label: 1M v 2 tau~0.600 beta 85.25 deg v~ 1.736 T 112 ms p 3 seed 102
      stance_s: 0.045775416495103555
      flight_s: 0.06597550667552643
      template_speed_mps: 1.999999999992991
      anchor_speed_mps: 2.1218944663344046
      anchor_flight_fraction: 0.6841680957519048
      fault: null
      setting: 1M
      beta_deg: 85.25163128615996
      tau: 0.6
    - label: 1M v 2 tau~0.700 beta 86.97 deg v~ 1.746 T 120 ms p 4 seed 101
      stance_s: 0.045163751038087105
      flight_s: 0.0749625372816197
      template_speed_mps: 1.9999999999999998
      anchor_speed_mps: 1.886572784945311
      anchor_flight_fraction: 0.6858759210389481
      fault: null
      setting: 1M
      beta_deg: 86.97073900827803
      tau: 0.7
    - label: 1M v 2 tau~0.700 beta 86.97 deg v~ 1.746 T 120 ms p 4 seed 102
      stance_s: 0.045163751038087105
      flight_s: 0.0749625372816197
      template_speed_mps: 1.9999999999999998
      anchor_speed_mps: 2.205273151544145
      anchor_flight_fraction: 0.7036467904657046
      fault: null
      setting: 1M
      beta_deg: 86.97073900827803
      tau: 0.7
    - label: 1M v 2 tau~0.800 beta 88.53 deg v~ 1.755 T 128 ms p 4 seed 101
      stance_s: 0.04450625462855654
      flight_s: 0.08310462879099201
      template_speed_mps: 1.999999999991341
      anchor_speed_mps: 1.9714528737129962
      anchor_flight_fraction: 0.6648615470165898
      fault: null
      setting: 1M
      beta_deg: 88.5328978983548
      tau: 0.8
    - label: 1M v 2 tau~0.800 beta 88.53 deg v~ 1.755 T 128 ms p 4 seed 102
      stance_s: 0.04450625462855654
      flight_s: 0.08310462879099201
      template_speed_mps: 1.999999999991341
      anchor_speed_mps: 2.1320263962395276
      anchor_flight_fraction: 0.6783800100961737
      fault: null
      setting: 1M
      beta_deg: 88.5328978983548
      tau: 0.8
    - label: 1M v 2 tau~0.642 beta 86.00 deg v~ 1.741 T 115 ms p 4 seed 101
      stance_s: 0.045524736697925824
      flight_s: 0.06988915048291316
      template_speed_mps: 1.9999999999754212
      anchor_speed_mps: 2.0329979690019933
      anchor_flight_fraction: 0.6690988521261296
      fault: null
      setting: 1M
      beta_deg: 86.0
      tau: 0.6422763756196834
    - label: 1M v 2 tau~0.642 beta 86.00 deg v~ 1.741 T 115 ms p 4 seed 102
      stance_s: 0.045524736697925824
      flight_s: 0.06988915048291316
      template_speed_mps: 1.9999999999754212
      anchor_speed_mps: 2.1861757677198272
      anchor_flight_fraction: 0.7046887991542676
      fault: null
      setting: 1M
      beta_deg: 86.0
      tau: 0.6422763756196834
    - label: 1M v 2 tau~0.765 beta 88.00 deg v~ 1.752 T 125 ms p 4 seed 101
      stance_s: 0.044740465119539656
      flight_s: 0.08033135990470652
      template_speed_mps: 1.9999999999945224
      anchor_speed_mps: 2.214903671193963
      anchor_flight_fraction: 0.6973448504559265
      fault: null
      setting: 1M
      beta_deg: 88.0
      tau: 0.7648787604612315
    - label: 1M v 2 tau~0.765 beta 88.00 deg v~ 1.752 T 125 ms p 4 seed 102
      stance_s: 0.044740465119539656
      flight_s: 0.08033135990470652
      template_speed_mps: 1.9999999999945224
      anchor_speed_mps: 2.1378447638464313
      anchor_flight_fraction: 0.724236316866951
      fault: null
      setting: 1M
      beta_deg: 88.0
      tau: 0.7648787604612315
    - label: 1M v 2 tau~0.832 beta 89.00 deg v~ 1.758 T 130 ms p 6 seed 101
      stance_s: 0.04429311178065671
      flight_s: 0.08553096230513126
      template_speed_mps: 1.9999999999984601
      anchor_speed_mps: 2.2633417410999273
      anchor_flight_fraction: 0.6998709585994074
      fault: null
      setting: 1M
      beta_deg: 89.0
      tau: 0.8316636276224353
    - label: 1M v 2 tau~0.832 beta 89.00 deg v~ 1.758 T 130 ms p 6 seed 102
      stance_s: 0.04429311178065671
      flight_s: 0.08553096230513126
      template_speed_mps: 1.9999999999984601
      anchor_speed_mps: 2.02036230701875
      anchor_flight_fraction: 0.6684425522411395
      fault: null
      setting: 1M
      beta_deg: 89.0
      tau: 0.8316636276224353
    - label: 1M v 2 tau~0.849 beta 89.25 deg v~ 1.760 T 131 ms p 6 seed 101
      stance_s: 0.04417616293364963
      flight_s: 0.08682763023823585
      template_speed_mps: 1.999999999997411
      anchor_speed_mps: 2.0994749618674318
      anchor_flight_fraction: 0.6949714929994106
      fault: null
      setting: 1M
      beta_deg: 89.25
      tau: 0.8489524762301246
    - label: 1M v 2 tau~0.849 beta 89.25 deg v~ 1.760 T 131 ms p 6 seed 102
      stance_s: 0.04417616293364963
      flight_s: 0.08682763023823585
      template_speed_mps: 1.999999999997411
      anchor_speed_mps: 1.4835970604199666
      anchor_flight_fraction: 0.6330086210843707
      fault: null
      setting: 1M
      beta_deg: 89.25
      tau: 0.8489524762301246
    - label: 1M v 2 tau~0.866 beta 89.50 deg v~ 1.761 T 132 ms p 6 seed 101
      stance_s: 0.04405728814822991
      flight_s: 0.08812283749462609
      template_speed_mps: 1.9999999999984617
      anchor_speed_mps: 2.141118824276029
      anchor_flight_fraction: 0.6881230134895086
      fault: null
      setting: 1M
      beta_deg: 89.49999999999999
      tau: 0.8664823379040997
    - label: 1M v 2 tau~0.866 beta 89.50 deg v~ 1.761 T 132 ms p 6 seed 102
      stance_s: 0.04405728814822991
      flight_s: 0.08812283749462609
      template_speed_mps: 1.9999999999984617
      anchor_speed_mps: 1.6783237606698669
      anchor_flight_fraction: 0.6496393976541698
      fault: null
      setting: 1M
      beta_deg: 89.49999999999999
      tau: 0.8664823379040997
    - label: 1M v 2 tau~0.884 beta 89.75 deg v~ 1.763 T 133 ms p 6 seed 101
      stance_s: 0.04393654676767177
      flight_s: 0.08941650356433649
      template_speed_mps: 1.9999999999998208
      anchor_speed_mps: 2.010756613176117
      anchor_flight_fraction: 0.6697992868596329
      fault: null
      setting: 1M
      beta_deg: 89.74999999999999
      tau: 0.8842551812863995
    - label: 1M v 2 tau~0.884 beta 89.75 deg v~ 1.763 T 133 ms p 6 seed 102
      stance_s: 0.04393654676767177
      flight_s: 0.08941650356433649
      template_speed_mps: 1.9999999999998208
      anchor_speed_mps: 1.902289693088964
      anchor_flight_fraction: 0.6900984606849594
      fault: null
      setting: 1M
      beta_deg: 89.74999999999999
      tau: 0.8842551812863995
    - label: 1M v 2.1 tau~0.700 beta 86.59 deg v~ 1.823 T 117 ms p 4 seed 101
      stance_s: 0.0430520955545491
      flight_s: 0.0735329696957782
      template_speed_mps: 2.099999999989301
      anchor_speed_mps: 2.4243058914218554
      anchor_flight_fraction: 0.7188891300454658
      fault: null
      setting: 1M
      beta_deg: 86.58603906203379
      tau: 0.7
    - label: 1M v 2.1 tau~0.700 beta 86.59 deg v~ 1.823 T 117 ms p 4 seed 102
      stance_s: 0.0430520955545491
      flight_s: 0.0735329696957782
      template_speed_mps: 2.099999999989301
      anchor_speed_mps: 2.1462394587595326
      anchor_flight_fraction: 0.7382693559272349
      fault: null
      setting: 1M
      beta_deg: 86.58603906203379
      tau: 0.7
    - label: 1M v 2.1 tau~0.800 beta 88.13 deg v~ 1.832 T 124 ms p 4 seed 101
      stance_s: 0.042545273311605486
      flight_s: 0.0817402939318947
      template_speed_mps: 2.099999999999488
      anchor_speed_mps: 2.1195774980248294
      anchor_flight_fraction: 0.7014154818527351
      fault: null
      setting: 1M
      beta_deg: 88.13345359055344
      tau: 0.8
    - label: 1M v 2.1 tau~0.800 beta 88.13 deg v~ 1.832 T 124 ms p 4 seed 102
      stance_s: 0.042545273311605486
      flight_s: 0.0817402939318947
      template_speed_mps: 2.099999999999488
      anchor_speed_mps: 2.038642816995405
      anchor_flight_fraction: 0.6484122227226143
      fault: null
      setting: 1M
      beta_deg: 88.13345359055344
      tau: 0.8
    - label: 1M v 2.1 tau~0.900 beta 89.55 deg v~ 1.841 T 131 ms p 6 seed 101
      stance_s: 0.0419963003540041
      flight_s: 0.08926533127130958
      template_speed_mps: 2.0999999999999983
      anchor_speed_mps: 2.167025541798168
      anchor_flight_fraction: 0.6751830376476299
      fault: null
      setting: 1M
      beta_deg: 89.55153539225809
      tau: 0.9
    - label: 1M v 2.1 tau~0.900 beta 89.55 deg v~ 1.841 T 131 ms p 6 seed 102
      stance_s: 0.0419963003540041
      flight_s: 0.08926533127130958
      template_speed_mps: 2.0999999999999983
      anchor_speed_mps: 2.050414322367877
      anchor_flight_fraction: 0.6976636851863885
      fault: null
      setting: 1M
      beta_deg: 89.55153539225809
      tau: 0.9
    - label: 1M v 2.1 tau~0.664 beta 86.00 deg v~ 1.820 T 114 ms p 4 seed 101
      stance_s: 0.0432162828034208
      flight_s: 0.07043096398913067
      template_speed_mps: 2.099999999980827
      anchor_speed_mps: 2.3716256174595425
      anchor_flight_fraction: 0.7007004205673748
      fault: null
      setting: 1M
      beta_deg: 86.0
      tau: 0.6644980834562133
    - label: 1M v 2.1 tau~0.664 beta 86.00 deg v~ 1.820 T 114 ms p 4 seed 102
      stance_s: 0.0432162828034208
      flight_s: 0.07043096398913067
      template_speed_mps: 2.099999999980827
      anchor_speed_mps: 2.1810511501214225
      anchor_flight_fraction: 0.7914673123581915
      fault: null
      setting: 1M
      beta_deg: 86.0
      tau: 0.6644980834562133
    - label: 1M v 2.1 tau~0.726 beta 87.00 deg v~ 1.826 T 119 ms p 4 seed 101
      stance_s: 0.04292664879552784
      flight_s: 0.07572680137795536
      template_speed_mps: 2.099999999997068
      anchor_speed_mps: 2.200649167437333
      anchor_flight_fraction: 0.6848262377945672
      fault: null
      setting: 1M
      beta_deg: 87.0
      tau: 0.7258504339487512
    - label: 1M v 2.1 tau~0.726 beta 87.00 deg v~ 1.826 T 119 ms p 4 seed 102
      stance_s: 0.04292664879552784
      flight_s: 0.07572680137795536
      template_speed_mps: 2.099999999997068
      anchor_speed_mps: 2.0120864777536207
      anchor_flight_fraction: 0.6806818054828195
      fault: null
      setting: 1M
      beta_deg: 87.0
      tau: 0.7258504339487512
    - label: 1M v 2.1 tau~0.791 beta 88.00 deg v~ 1.831 T 124 ms p 4 seed 101
      stance_s: 0.04259294823138464
      flight_s: 0.08103197993788819
      template_speed_mps: 2.0999999999999077
      anchor_speed_mps: 2.2244678044981505
      anchor_flight_fraction: 0.7008385745064303
      fault: null
      setting: 1M
      beta_deg: 88.0
      tau: 0.7910083581528956
    - label: 1M v 2.1 tau~0.791 beta 88.00 deg v~ 1.831 T 124 ms p 4 seed 102
      stance_s: 0.04259294823138464
      flight_s: 0.08103197993788819
      template_speed_mps: 2.0999999999999077
      anchor_speed_mps: 2.320022495971854
      anchor_flight_fraction: 0.6729602354235245
      fault: null
      setting: 1M
      beta_deg: 88.0
      tau: 0.7910083581528956
    - label: 1M v 2.1 tau~0.860 beta 89.00 deg v~ 1.837 T 129 ms p 6 seed 101
      stance_s: 0.04221873572161057
      flight_s: 0.0863394458699633
      template_speed_mps: 2.0999999999976136
      anchor_speed_mps: 1.7002326747086198
      anchor_flight_fraction: 0.6747511796024014
      fault: null
      setting: 1M
      beta_deg: 89.0
      tau: 0.8601265657685404
    - label: 1M v 2.1 tau~0.860 beta 89.00 deg v~ 1.837 T 129 ms p 6 seed 102
      stance_s: 0.04221873572161057
      flight_s: 0.0863394458699633
      template_speed_mps: 2.0999999999976136
      anchor_speed_mps: 2.1055173600990664
      anchor_flight_fraction: 0.6258550922371423
      fault: null
      setting: 1M
      beta_deg: 89.0
      tau: 0.8601265657685404
    - label: 1M v 2.1 tau~0.878 beta 89.25 deg v~ 1.839 T 130 ms p 6 seed 101
      stance_s: 0.04211926780230187
      flight_s: 0.08766590809020852
      template_speed_mps: 2.099999999999404
      anchor_speed_mps: 2.243020417340441
      anchor_flight_fraction: 0.6795918930496295
      fault: null
      setting: 1M
      beta_deg: 89.25
      tau: 0.8780435042480057
    - label: 1M v 2.1 tau~0.878 beta 89.25 deg v~ 1.839 T 130 ms p 6 seed 102
      stance_s: 0.04211926780230187
      flight_s: 0.08766590809020852
      template_speed_mps: 2.099999999999404
      anchor_speed_mps: 2.2069326802994986
      anchor_flight_fraction: 0.6575664210452875
      fault: null
      setting: 1M
      beta_deg: 89.25
      tau: 0.8780435042480057
    - label: 1M v 2.1 tau~0.896 beta 89.50 deg v~ 1.840 T 131 ms p 6 seed 101
      stance_s: 0.04201754491421155
      flight_s: 0.08899201734541447
      template_speed_mps: 2.099999999999996
      anchor_speed_mps: 2.0312117482915424
      anchor_flight_fraction: 0.669292396347235
      fault: null
      setting: 1M
      beta_deg: 89.49999999999999
      tau: 0.8962204280992562
    - label: 1M v 2.1 tau~0.896 beta 89.50 deg v~ 1.840 T 131 ms p 6 seed 102
      stance_s: 0.04201754491421155
      flight_s: 0.08899201734541447
      template_speed_mps: 2.099999999999996
      anchor_speed_mps: 2.091755051936385
      anchor_flight_fraction: 0.7310590433211022
      fault: null
      setting: 1M
      beta_deg: 89.49999999999999
      tau: 0.8962204280992562
    - label: 1M v 2.1 tau~0.915 beta 89.75 deg v~ 1.842 T 132 ms p 6 seed 101
      stance_s: 0.04191362275373637
      flight_s: 0.09031768174920635
      template_speed_mps: 2.099999999999934
      anchor_speed_mps: 1.9474494106170883
      anchor_flight_fraction: 0.7172169428480988
      fault: null
      setting: 1M
      beta_deg: 89.74999999999999
      tau: 0.9146598704165241
    - label: 1M v 2.1 tau~0.915 beta 89.75 deg v~ 1.842 T 132 ms p 6 seed 102
      stance_s: 0.04191362275373637
      flight_s: 0.09031768174920635
      template_speed_mps: 2.099999999999934
      anchor_speed_mps: 2.0435574267431775
      anchor_flight_fraction: 0.7098786762834388
      fault: null
      setting: 1M
      beta_deg: 89.74999999999999
      tau: 0.9146598704165241
  500k:
    format: tdrslip-anchor-1
    speed_ratio:
      features:
      - T_s
      - T_f
      - v
      coef:
      - 2.579274684497481
      - -9.585231521525165
      - -3.0244345625190623
      - -0.3867858930921834
      residual_sd: 0.06379768300297901
      cov:
      - - 243.28727613944213
        - -2268.720205144932
        - -304.44405837346386
        - -48.223975286136444
      - - -2268.720205144936
        - 21338.242772083784
        - 2752.737976536649
        - 447.82770176233595
      - - -304.44405837345244
        - 2752.7379765365376
        - 475.32128049903554
        - 58.76372094056586
      - - -48.22397528613686
        - 447.827701762339
        - 58.763720940568625
        - 9.699253357123785
      loo_sd:
        ? ''
        : 0.0820486143585752
        T_s+T_f: 0.06844049818015309
        T_s+T_f+v: 0.06758914554918104
        T_s+T_f+v+beta+tau: 0.07035932233211165
    flight_fraction:
      coef:
      - 0.8697787535529253
      - -2.955499935363941
      - -0.8121532904023706
      residual_sd: 0.036869993882472044
    stance_range_s:
    - 0.050793818750665666
    - 0.07035089587405469
    flight_range_s:
    - 0.06259362996043846
    - 0.10178263684607093
    samples:
    - label: 500k v 1.4 tau~0.400 beta 84.31 deg v~ 1.265 T 139 ms p 4 seed 101
      stance_s: 0.07035089587405469
      flight_s: 0.06866285327275605
      template_speed_mps: 1.3999999999999988
      anchor_speed_mps: 1.394193538482426
      anchor_flight_fraction: 0.5765127041871974
      fault: null
      setting: 500k
      beta_deg: 84.30846626052212
      tau: 0.4
    - label: 500k v 1.4 tau~0.400 beta 84.31 deg v~ 1.265 T 139 ms p 4 seed 102
      stance_s: 0.07035089587405469
      flight_s: 0.06866285327275605
      template_speed_mps: 1.3999999999999988
      anchor_speed_mps: 1.6603032584086994
      anchor_flight_fraction: 0.6011208775453513
      fault: null
      setting: 500k
      beta_deg: 84.30846626052212
      tau: 0.4
    - label: 500k v 1.4 tau~0.500 beta 86.46 deg v~ 1.282 T 148 ms p 4 seed 101
      stance_s: 0.06717795173312054
      flight_s: 0.08118379082331909
      template_speed_mps: 1.3999999999040715
      anchor_speed_mps: 1.6070631887276936
      anchor_flight_fraction: 0.6073852271487811
      fault: null
      setting: 500k
      beta_deg: 86.45579540790256
      tau: 0.5
    - label: 500k v 1.4 tau~0.500 beta 86.46 deg v~ 1.282 T 148 ms p 4 seed 102
      stance_s: 0.06717795173312054
      flight_s: 0.08118379082331909
      template_speed_mps: 1.3999999999040715
      anchor_speed_mps: 1.698350540282279
      anchor_flight_fraction: 0.6219135974340475
      fault: null
      setting: 500k
      beta_deg: 86.45579540790256
      tau: 0.5
    - label: 500k v 1.4 tau~0.600 beta 88.40 deg v~ 1.297 T 156 ms p 6 seed 101
      stance_s: 0.06446132040348158
      flight_s: 0.09167335120031883
      template_speed_mps: 1.3999999999933963
      anchor_speed_mps: 1.5399752762638563
      anchor_flight_fraction: 0.6261508709742855
      fault: null
      setting: 500k
      beta_deg: 88.39711817020479
      tau: 0.6
    - label: 500k v 1.4 tau~0.600 beta 88.40 deg v~ 1.297 T 156 ms p 6 seed 102
      stance_s: 0.06446132040348158
      flight_s: 0.09167335120031883
      template_speed_mps: 1.3999999999933963
      anchor_speed_mps: 1.686001505895759
      anchor_flight_fraction: 0.5955425520426016
      fault: null
      setting: 500k
      beta_deg: 88.39711817020479
      tau: 0.6
    - label: 500k v 1.4 tau~0.675 beta 89.75 deg v~ 1.308 T 161 ms p 6 seed 101
      stance_s: 0.06263198781694915
      flight_s: 0.09856193323697775
      template_speed_mps: 1.3999999999999972
      anchor_speed_mps: 1.5248204401377365
      anchor_flight_fraction: 0.6283682509792643
      fault: null
      setting: 500k
      beta_deg: 89.74999999999999
      tau: 0.6753134930038419
    - label: 500k v 1.4 tau~0.675 beta 89.75 deg v~ 1.308 T 161 ms p 6 seed 102
      stance_s: 0.06263198781694915
      flight_s: 0.09856193323697775
      template_speed_mps: 1.3999999999999972
      anchor_speed_mps: 1.6375418812885656
      anchor_flight_fraction: 0.6541984113291697
      fault: null
      setting: 500k
      beta_deg: 89.74999999999999
      tau: 0.6753134930038419
    - label: 500k v 1.5 tau~0.400 beta 84.28 deg v~ 1.341 T 136 ms p 4 seed 101
      stance_s: 0.06730920778765916
      flight_s: 0.06866998756366913
      template_speed_mps: 1.4999999999999987
      anchor_speed_mps: 1.674162907346712
      anchor_flight_fraction: 0.5999870811900289
      fault: null
      setting: 500k
      beta_deg: 84.28464367770482
      tau: 0.4
    - label: 500k v 1.5 tau~0.400 beta 84.28 deg v~ 1.341 T 136 ms p 4 seed 102
      stance_s: 0.06730920778765916
      flight_s: 0.06866998756366913
      template_speed_mps: 1.4999999999999987
      anchor_speed_mps: 1.7168882637121292
      anchor_flight_fraction: 0.6011212685720364
      fault: null
      setting: 500k
      beta_deg: 84.28464367770482
      tau: 0.4
    - label: 500k v 1.5 tau~0.500 beta 86.40 deg v~ 1.358 T 146 ms p 4 seed 101
      stance_s: 0.06466452503049579
      flight_s: 0.0815477191486035
      template_speed_mps: 1.4999999999999996
      anchor_speed_mps: 1.7857005522621223
      anchor_flight_fraction: 0.6075030871933698
      fault: null
      setting: 500k
      beta_deg: 86.40264174164362
      tau: 0.5
    - label: 500k v 1.5 tau~0.500 beta 86.40 deg v~ 1.358 T 146 ms p 4 seed 102
      stance_s: 0.06466452503049579
      flight_s: 0.0815477191486035
      template_speed_mps: 1.4999999999999996
      anchor_speed_mps: 1.758835615775186
      anchor_flight_fraction: 0.5860805512032585
      fault: null
      setting: 500k
      beta_deg: 86.40264174164362
      tau: 0.5
    - label: 500k v 1.5 tau~0.600 beta 88.30 deg v~ 1.373 T 155 ms p 6 seed 101
      stance_s: 0.06232539912547982
      flight_s: 0.09241271422529057
      template_speed_mps: 1.499999999989002
      anchor_speed_mps: 1.7670874848721134
      anchor_flight_fraction: 0.6137672653214059
      fault: null
      setting: 500k
      beta_deg: 88.30434500071978
      tau: 0.6
    - label: 500k v 1.5 tau~0.600 beta 88.30 deg v~ 1.373 T 155 ms p 6 seed 102
      stance_s: 0.06232539912547982
      flight_s: 0.09241271422529057
      template_speed_mps: 1.499999999989002
      anchor_speed_mps: 1.765031283437051
      anchor_flight_fraction: 0.6790838443759639
      fault: null
      setting: 500k
      beta_deg: 88.30434500071978
      tau: 0.6
    - label: 500k v 1.5 tau~0.683 beta 89.75 deg v~ 1.385 T 161 ms p 6 seed 101
      stance_s: 0.06056224481086826
      flight_s: 0.10025804632327066
      template_speed_mps: 1.499999999999998
      anchor_speed_mps: 1.6202479320857235
      anchor_flight_fraction: 0.5788131104499609
      fault: null
      setting: 500k
      beta_deg: 89.74999999999999
      tau: 0.6828238564615852
    - label: 500k v 1.5 tau~0.683 beta 89.75 deg v~ 1.385 T 161 ms p 6 seed 102
      stance_s: 0.06056224481086826
      flight_s: 0.10025804632327066
      template_speed_mps: 1.499999999999998
      anchor_speed_mps: 1.6402890136866455
      anchor_flight_fraction: 0.5791797251633152
      fault: null
      setting: 500k
      beta_deg: 89.74999999999999
      tau: 0.6828238564615852
    - label: 500k v 1.6 tau~0.400 beta 84.28 deg v~ 1.418 T 133 ms p 4 seed 101
      stance_s: 0.0645395781799118
      flight_s: 0.06827984794991387
      template_speed_mps: 1.599999999999999
      anchor_speed_mps: 1.9141672091903021
      anchor_flight_fraction: 0.605264096396993
      fault: null
      setting: 500k
      beta_deg: 84.27672280018362
      tau: 0.4
    - label: 500k v 1.6 tau~0.400 beta 84.28 deg v~ 1.418 T 133 ms p 4 seed 102
      stance_s: 0.0645395781799118
      flight_s: 0.06827984794991387
      template_speed_mps: 1.599999999999999
      anchor_speed_mps: 1.852657038692458
      anchor_flight_fraction: 0.5923448984821121
      fault: null
      setting: 500k
      beta_deg: 84.27672280018362
      tau: 0.4
    - label: 500k v 1.6 tau~0.500 beta 86.38 deg v~ 1.435 T 144 ms p 4 seed 101
      stance_s: 0.06234926485364766
      flight_s: 0.08149069246048343
      template_speed_mps: 1.6000000000000014
      anchor_speed_mps: 1.6585118148424818
      anchor_flight_fraction: 0.6012713424648182
      fault: null
      setting: 500k
      beta_deg: 86.37540573013088
      tau: 0.5
    - label: 500k v 1.6 tau~0.500 beta 86.38 deg v~ 1.435 T 144 ms p 4 seed 102
      stance_s: 0.06234926485364766
      flight_s: 0.08149069246048343
      template_speed_mps: 1.6000000000000014
      anchor_speed_mps: 1.9027575124506917
      anchor_flight_fraction: 0.6077558813355612
      fault: null
      setting: 500k
      beta_deg: 86.37540573013088
      tau: 0.5
    - label: 500k v 1.6 tau~0.600 beta 88.25 deg v~ 1.450 T 153 ms p 6 seed 101
      stance_s: 0.060343448730178294
      flight_s: 0.09270669642899888
      template_speed_mps: 1.5999999999999983
      anchor_speed_mps: 1.6556173036069566
      anchor_flight_fraction: 0.645205836454663
      fault: null
      setting: 500k
      beta_deg: 88.24786731070736
      tau: 0.6
    - label: 500k v 1.6 tau~0.600 beta 88.25 deg v~ 1.450 T 153 ms p 6 seed 102
      stance_s: 0.060343448730178294
      flight_s: 0.09270669642899888
      template_speed_mps: 1.5999999999999983
      anchor_speed_mps: 1.817789282240301
      anchor_flight_fraction: 0.6870782089130625
      fault: null
      setting: 500k
      beta_deg: 88.24786731070736
      tau: 0.6
    - label: 500k v 1.6 tau~0.688 beta 89.75 deg v~ 1.462 T 160 ms p 6 seed 101
      stance_s: 0.058702731696103454
      flight_s: 0.10132287309438263
      template_speed_mps: 1.599999999999998
      anchor_speed_mps: 1.6235781775087246
      anchor_flight_fraction: 0.5125799928460845
      fault: null
      setting: 500k
      beta_deg: 89.74999999999999
      tau: 0.688012567972391
    - label: 500k v 1.6 tau~0.688 beta 89.75 deg v~ 1.462 T 160 ms p 6 seed 102
      stance_s: 0.058702731696103454
      flight_s: 0.10132287309438263
      template_speed_mps: 1.599999999999998
      anchor_speed_mps: 1.7503133467754937
      anchor_flight_fraction: 0.6461831526769324
      fault: null
      setting: 500k
      beta_deg: 89.74999999999999
      tau: 0.688012567972391
    - label: 500k v 1.9 tau~0.400 beta 84.24 deg v~ 1.653 T 123 ms p 4 seed 101
      stance_s: 0.057234923714905545
      flight_s: 0.06542459913205177
      template_speed_mps: 1.8999999999988602
      anchor_speed_mps: 2.050872361768053
      anchor_flight_fraction: 0.6764848610634274
      fault: null
      setting: 500k
      beta_deg: 84.23766202793142
      tau: 0.4
    - label: 500k v 1.9 tau~0.400 beta 84.24 deg v~ 1.653 T 123 ms p 4 seed 102
      stance_s: 0.057234923714905545
      flight_s: 0.06542459913205177
      template_speed_mps: 1.8999999999988602
      anchor_speed_mps: 2.0866954021537043
      anchor_flight_fraction: 0.6685199297007656
      fault: null
      setting: 500k
      beta_deg: 84.23766202793142
      tau: 0.4
    - label: 500k v 1.9 tau~0.500 beta 86.33 deg v~ 1.668 T 136 ms p 4 seed 101
      stance_s: 0.056128792823634886
      flight_s: 0.07941423692958038
      template_speed_mps: 1.8999999999999992
      anchor_speed_mps: 1.8295774210600002
      anchor_flight_fraction: 0.6542154070045934
      fault: null
      setting: 500k
      beta_deg: 86.32755361632343
      tau: 0.5
    - label: 500k v 1.9 tau~0.500 beta 86.33 deg v~ 1.668 T 136 ms p 4 seed 102
      stance_s: 0.056128792823634886
      flight_s: 0.07941423692958038
      template_speed_mps: 1.8999999999999992
      anchor_speed_mps: 2.0619934820537997
      anchor_flight_fraction: 0.6747110884116043
      fault: null
      setting: 500k
      beta_deg: 86.32755361632343
      tau: 0.5
    - label: 500k v 1.9 tau~0.600 beta 88.16 deg v~ 1.682 T 146 ms p 4 seed 101
      stance_s: 0.0549458225787214
      flight_s: 0.09149556862120849
      template_speed_mps: 1.8999999999999992
      anchor_speed_mps: 2.1481727789910763
      anchor_flight_fraction: 0.6776079797672485
      fault: null
      setting: 500k
      beta_deg: 88.16022425022055
      tau: 0.6
    - label: 500k v 1.9 tau~0.600 beta 88.16 deg v~ 1.682 T 146 ms p 4 seed 102
      stance_s: 0.0549458225787214
      flight_s: 0.09149556862120849
      template_speed_mps: 1.8999999999999992
      anchor_speed_mps: 1.908575497045426
      anchor_flight_fraction: 0.6255690599421415
      fault: null
      setting: 500k
      beta_deg: 88.16022425022055
      tau: 0.6
    - label: 500k v 1.9 tau~0.697 beta 89.75 deg v~ 1.695 T 156 ms p 3 seed 101
      stance_s: 0.0537776458347885
      flight_s: 0.10178263684607093
      template_speed_mps: 1.8999999999999984
      anchor_speed_mps: .nan
      anchor_flight_fraction: .nan
      fault: 'fell over: roll 17.5 deg, pitch -60.2 deg (limit 60) at t = 2.900 s'
      setting: 500k
      beta_deg: 89.74999999999999
      tau: 0.6968293260410778
    - label: 500k v 1.9 tau~0.697 beta 89.75 deg v~ 1.695 T 156 ms p 3 seed 102
      stance_s: 0.0537776458347885
      flight_s: 0.10178263684607093
      template_speed_mps: 1.8999999999999984
      anchor_speed_mps: 1.9887807651555498
      anchor_flight_fraction: 0.5964279647793403
      fault: null
      setting: 500k
      beta_deg: 89.74999999999999
      tau: 0.6968293260410778
    - label: 500k v 2 tau~0.400 beta 84.20 deg v~ 1.732 T 119 ms p 4 seed 101
      stance_s: 0.055034926573983615
      flight_s: 0.06407627396607939
      template_speed_mps: 1.9999999999706808
      anchor_speed_mps: 2.268210839975243
      anchor_flight_fraction: 0.646541395689682
      fault: null
      setting: 500k
      beta_deg: 84.20163946720191
      tau: 0.4
    - label: 500k v 2 tau~0.400 beta 84.20 deg v~ 1.732 T 119 ms p 4 seed 102
      stance_s: 0.055034926573983615
      flight_s: 0.06407627396607939
      template_speed_mps: 1.9999999999706808
      anchor_speed_mps: 2.3176610346766546
      anchor_flight_fraction: 0.6578544014187939
      fault: null
      setting: 500k
      beta_deg: 84.20163946720191
      tau: 0.4
    - label: 500k v 2 tau~0.500 beta 86.30 deg v~ 1.746 T 132 ms p 4 seed 101
      stance_s: 0.05422302588741597
      flight_s: 0.07824148368048785
      template_speed_mps: 1.999999999999998
      anchor_speed_mps: 2.005068218747437
      anchor_flight_fraction: 0.5950593409843384
      fault: null
      setting: 500k
      beta_deg: 86.3012991617244
      tau: 0.5
    - label: 500k v 2 tau~0.500 beta 86.30 deg v~ 1.746 T 132 ms p 4 seed 102
      stance_s: 0.05422302588741597
      flight_s: 0.07824148368048785
      template_speed_mps: 1.999999999999998
      anchor_speed_mps: 2.1240518520676983
      anchor_flight_fraction: 0.7138095743217197
      fault: null
      setting: 500k
      beta_deg: 86.3012991617244
      tau: 0.5
    - label: 500k v 2 tau~0.600 beta 88.13 deg v~ 1.760 T 144 ms p 4 seed 101
      stance_s: 0.053270004424696864
      flight_s: 0.0905421057424266
      template_speed_mps: 2.0000000000000004
      anchor_speed_mps: 1.7817760964436757
      anchor_flight_fraction: 0.5832980633908885
      fault: null
      setting: 500k
      beta_deg: 88.13299887573326
      tau: 0.6
    - label: 500k v 2 tau~0.600 beta 88.13 deg v~ 1.760 T 144 ms p 4 seed 102
      stance_s: 0.053270004424696864
      flight_s: 0.0905421057424266
      template_speed_mps: 2.0000000000000004
      anchor_speed_mps: 2.1596166497486284
      anchor_flight_fraction: 0.7248872853312238
      fault: null
      setting: 500k
      beta_deg: 88.13299887573326
      tau: 0.6
    - label: 500k v 2 tau~0.699 beta 89.75 deg v~ 1.773 T 154 ms p 3 seed 101
      stance_s: 0.05225925446103049
      flight_s: 0.10128857757710319
      template_speed_mps: 1.9999999999908626
      anchor_speed_mps: 1.8262977603469572
      anchor_flight_fraction: 0.6174806812460669
      fault: null
      setting: 500k
      beta_deg: 89.74999999999999
      tau: 0.6990555734864439
    - label: 500k v 2 tau~0.699 beta 89.75 deg v~ 1.773 T 154 ms p 3 seed 102
      stance_s: 0.05225925446103049
      flight_s: 0.10128857757710319
      template_speed_mps: 1.9999999999908626
      anchor_speed_mps: 2.015486470060681
      anchor_flight_fraction: 0.6012025840496457
      fault: null
      setting: 500k
      beta_deg: 89.74999999999999
      tau: 0.6990555734864439
    - label: 500k v 2.1 tau~0.400 beta 84.15 deg v~ 1.811 T 116 ms p 3 seed 101
      stance_s: 0.05292668986852846
      flight_s: 0.06259362996043846
      template_speed_mps: 2.099999999957896
      anchor_speed_mps: 2.045725406406869
      anchor_flight_fraction: 0.6563557766344563
      fault: null
      setting: 500k
      beta_deg: 84.14989977964697
      tau: 0.4
    - label: 500k v 2.1 tau~0.400 beta 84.15 deg v~ 1.811 T 116 ms p 3 seed 102
      stance_s: 0.05292668986852846
      flight_s: 0.06259362996043846
      template_speed_mps: 2.099999999957896
      anchor_speed_mps: 2.3113866045288485
      anchor_flight_fraction: 0.6994299518236028
      fault: null
      setting: 500k
      beta_deg: 84.14989977964697
      tau: 0.4
    - label: 500k v 2.1 tau~0.500 beta 86.26 deg v~ 1.825 T 129 ms p 4 seed 101
      stance_s: 0.05238240793878263
      flight_s: 0.07689091885139461
      template_speed_mps: 2.099999999990599
      anchor_speed_mps: .nan
      anchor_flight_fraction: .nan
      fault: 'fell over: roll -19.9 deg, pitch -60.4 deg (limit 60) at t = 3.270 s'
      setting: 500k
      beta_deg: 86.26402946490543
      tau: 0.5
    - label: 500k v 2.1 tau~0.500 beta 86.26 deg v~ 1.825 T 129 ms p 4 seed 102
      stance_s: 0.05238240793878263
      flight_s: 0.07689091885139461
      template_speed_mps: 2.099999999990599
      anchor_speed_mps: 2.123768468525908
      anchor_flight_fraction: 0.6223530427826547
      fault: null
      setting: 500k
      beta_deg: 86.26402946490543
      tau: 0.5
    - label: 500k v 2.1 tau~0.600 beta 88.10 deg v~ 1.838 T 141 ms p 4 seed 101
      stance_s: 0.051641280488933405
      flight_s: 0.08937491543243489
      template_speed_mps: 2.1
      anchor_speed_mps: 2.42359458034492
      anchor_flight_fraction: 0.6529576610728047
      fault: null
      setting: 500k
      beta_deg: 88.09943009975798
      tau: 0.6
    - label: 500k v 2.1 tau~0.600 beta 88.10 deg v~ 1.838 T 141 ms p 4 seed 102
      stance_s: 0.051641280488933405
      flight_s: 0.08937491543243489
      template_speed_mps: 2.1
      anchor_speed_mps: 2.0528371097278253
      anchor_flight_fraction: 0.651360656305143
      fault: null
      setting: 500k
      beta_deg: 88.09943009975798
      tau: 0.6
    - label: 500k v 2.1 tau~0.700 beta 89.73 deg v~ 1.851 T 151 ms p 2 seed 101
      stance_s: 0.050793818750665666
      flight_s: 0.1004270904248298
      template_speed_mps: 2.0999999999989076
      anchor_speed_mps: 2.1707177205182693
      anchor_flight_fraction: 0.6218307114109864
      fault: null
      setting: 500k
      beta_deg: 89.72798254020982
      tau: 0.7
    - label: 500k v 2.1 tau~0.700 beta 89.73 deg v~ 1.851 T 151 ms p 2 seed 102
      stance_s: 0.050793818750665666
      flight_s: 0.1004270904248298
      template_speed_mps: 2.0999999999989076
      anchor_speed_mps: 2.0162366202152477
      anchor_flight_fraction: 0.6085688280053072
      fault: null
      setting: 500k
      beta_deg: 89.72798254020982
      tau: 0.7
    - label: 500k v 2.1 tau~0.404 beta 84.25 deg v~ 1.812 T 116 ms p 3 seed 101
      stance_s: 0.05290889325192547
      flight_s: 0.06326632218829857
      template_speed_mps: 2.0999999999999996
      anchor_speed_mps: 2.1871716413381654
      anchor_flight_fraction: 0.6251684368805795
      fault: null
      setting: 500k
      beta_deg: 84.25
      tau: 0.4043903087121804
    - label: 500k v 2.1 tau~0.404 beta 84.25 deg v~ 1.812 T 116 ms p 3 seed 102
      stance_s: 0.05290889325192547
      flight_s: 0.06326632218829857
      template_speed_mps: 2.0999999999999996
      anchor_speed_mps: 2.249358196129428
      anchor_flight_fraction: 0.6572845752620516
      fault: null
      setting: 500k
      beta_deg: 84.25
      tau: 0.4043903087121804
  none:
    format: tdrslip-anchor-1
    speed_ratio:
      features:
      - T_s
      - T_f
      - v
      coef:
      - 10.09468497445451
      - -78.24397930196999
      - -3.2005774479651303
      - -1.4410304629864454
      residual_sd: 0.08340300151313852
      cov:
      - - 675.8886383182169
        - -6093.633963587099
        - 10.950283795255759
        - -107.8907916230431
      - - -6093.633963587185
        - 55074.125536256004
        - -96.46863204561733
        - 967.3019163310884
      - - 10.950283795254872
        - -96.46863204560799
        - 8.973143213016217
        - -2.4129778773042148
      - - -107.8907916230396
        - 967.301916331043
        - -2.412977877304302
        - 17.480621901247094
      loo_sd:
        ? ''
        : 0.18587171174261452
        T_s+T_f: 0.09980051323695743
        T_s+T_f+v: 0.08917673597717805
    flight_fraction:
      coef:
      - 0.8516383835921847
      - -3.086682977674676
      - -0.0776951217479117
      residual_sd: 0.05638300947872985
    stance_range_s:
    - 0.07307181101651095
    - 0.08574538365866781
    flight_range_s:
    - 0.05608235700207038
    - 0.2229382167282362
    samples:
    - label: none v 1.5 tau~0.000 beta 76.00 deg v~ 1.305 T 151 ms p 4 seed 101
      stance_s: 0.08574538365866781
      flight_s: 0.06565719614995948
      template_speed_mps: 1.4999999999974045
      anchor_speed_mps: 1.3088841075186495
      anchor_flight_fraction: 0.5710592606586997
      fault: null
      setting: none
      beta_deg: 76.0
      tau: 0.0
    - label: none v 1.5 tau~0.000 beta 76.00 deg v~ 1.305 T 151 ms p 4 seed 102
      stance_s: 0.08574538365866781
      flight_s: 0.06565719614995948
      template_speed_mps: 1.4999999999974045
      anchor_speed_mps: 1.224684241684561
      anchor_flight_fraction: 0.5298747901257388
      fault: null
      setting: none
      beta_deg: 76.0
      tau: 0.0
    - label: none v 1.5 tau~0.000 beta 77.00 deg v~ 1.350 T 188 ms p 4 seed 101
      stance_s: 0.08443314665461198
      flight_s: 0.10391002366028479
      template_speed_mps: 1.500000000000002
      anchor_speed_mps: 1.6419995982161644
      anchor_flight_fraction: 0.548484647815553
      fault: null
      setting: none
      beta_deg: 77.0
      tau: 0.0
    - label: none v 1.5 tau~0.000 beta 77.00 deg v~ 1.350 T 188 ms p 4 seed 102
      stance_s: 0.08443314665461198
      flight_s: 0.10391002366028479
      template_speed_mps: 1.500000000000002
      anchor_speed_mps: 1.791681788857278
      anchor_flight_fraction: 0.5612052359494789
      fault: null
      setting: none
      beta_deg: 77.0
      tau: 0.0
    - label: none v 1.5 tau~0.000 beta 78.00 deg v~ 1.407 T 223 ms p 2 seed 101
      stance_s: 0.08320666689950737
      flight_s: 0.13946385654026003
      template_speed_mps: 1.4999999999996432
      anchor_speed_mps: 1.3711220264401929
      anchor_flight_fraction: 0.6281998682890276
      fault: null
      setting: none
      beta_deg: 78.0
      tau: 0.0
    - label: none v 1.5 tau~0.000 beta 78.00 deg v~ 1.407 T 223 ms p 2 seed 102
      stance_s: 0.08320666689950737
      flight_s: 0.13946385654026003
      template_speed_mps: 1.4999999999996432
      anchor_speed_mps: 1.3846096488474782
      anchor_flight_fraction: 0.6005705078067066
      fault: null
      setting: none
      beta_deg: 78.0
      tau: 0.0
    - label: none v 1.6 tau~0.000 beta 77.00 deg v~ 1.395 T 157 ms p 4 seed 101
      stance_s: 0.08325748266609838
      flight_s: 0.07377469851044527
      template_speed_mps: 1.5999999999987804
      anchor_speed_mps: 1.6853050727784642
      anchor_flight_fraction: 0.6153101354467276
      fault: null
      setting: none
      beta_deg: 77.0
      tau: 0.0
    - label: none v 1.6 tau~0.000 beta 77.00 deg v~ 1.395 T 157 ms p 4 seed 102
      stance_s: 0.08325748266609838
      flight_s: 0.07377469851044527
      template_speed_mps: 1.5999999999987804
      anchor_speed_mps: 1.7014862450905193
      anchor_flight_fraction: 0.6178200132367394
      fault: null
      setting: none
      beta_deg: 77.0
      tau: 0.0
    - label: none v 1.6 tau~0.000 beta 78.00 deg v~ 1.435 T 191 ms p 4 seed 101
      stance_s: 0.08254854024073709
      flight_s: 0.10807467028609039
      template_speed_mps: 1.5999999999999983
      anchor_speed_mps: 1.6300407913091377
      anchor_flight_fraction: 0.6153065958742993
      fault: null
      setting: none
      beta_deg: 78.0
      tau: 0.0
    - label: none v 1.6 tau~0.000 beta 78.00 deg v~ 1.435 T 191 ms p 4 seed 102
      stance_s: 0.08254854024073709
      flight_s: 0.10807467028609039
      template_speed_mps: 1.5999999999999983
      anchor_speed_mps: 1.5578954646772225
      anchor_flight_fraction: 0.6421240490176358
      fault: null
      setting: none
      beta_deg: 78.0
      tau: 0.0
    - label: none v 1.9 tau~0.000 beta 79.00 deg v~ 1.636 T 147 ms p 4 seed 101
      stance_s: 0.07704689070225632
      flight_s: 0.07030924556468296
      template_speed_mps: 1.899999999999529
      anchor_speed_mps: .nan
      anchor_flight_fraction: .nan
      fault: 'fell over: roll -26.1 deg, pitch -60.9 deg (limit 60) at t = 2.420 s'
      setting: none
      beta_deg: 79.0
      tau: 0.0
    - label: none v 1.9 tau~0.000 beta 79.00 deg v~ 1.636 T 147 ms p 4 seed 102
      stance_s: 0.07704689070225632
      flight_s: 0.07030924556468296
      template_speed_mps: 1.899999999999529
      anchor_speed_mps: 2.1916365274268705
      anchor_flight_fraction: 0.5771492295166043
      fault: null
      setting: none
      beta_deg: 79.0
      tau: 0.0
    - label: none v 1.9 tau~0.000 beta 80.00 deg v~ 1.662 T 174 ms p 3 seed 101
      stance_s: 0.07744795708323134
      flight_s: 0.0966752269984315
      template_speed_mps: 1.8999999999997506
      anchor_speed_mps: 1.9694984649799774
      anchor_flight_fraction: 0.5919119228976187
      fault: null
      setting: none
      beta_deg: 80.0
      tau: 0.0
    - label: none v 1.9 tau~0.000 beta 80.00 deg v~ 1.662 T 174 ms p 3 seed 102
      stance_s: 0.07744795708323134
      flight_s: 0.0966752269984315
      template_speed_mps: 1.8999999999997506
      anchor_speed_mps: 2.019469447906457
      anchor_flight_fraction: 0.6447722662471127
      fault: null
      setting: none
      beta_deg: 80.0
      tau: 0.0
    - label: none v 1.9 tau~0.000 beta 81.00 deg v~ 1.695 T 202 ms p 2 seed 101
      stance_s: 0.07753174580832224
      flight_s: 0.12455739348310577
      template_speed_mps: 1.8999999999999795
      anchor_speed_mps: 1.7751539443261737
      anchor_flight_fraction: 0.5905061324217105
      fault: null
      setting: none
      beta_deg: 81.0
      tau: 0.0
    - label: none v 1.9 tau~0.000 beta 81.00 deg v~ 1.695 T 202 ms p 2 seed 102
      stance_s: 0.07753174580832224
      flight_s: 0.12455739348310577
      template_speed_mps: 1.8999999999999795
      anchor_speed_mps: 1.6238265810195482
      anchor_flight_fraction: 0.4839275238735388
      fault: null
      setting: none
      beta_deg: 81.0
      tau: 0.0
    - label: none v 1.9 tau~0.000 beta 82.00 deg v~ 1.738 T 231 ms p 2 seed 101
      stance_s: 0.07730477578933939
      flight_s: 0.15355976010791483
      template_speed_mps: 1.8999999999991644
      anchor_speed_mps: 1.3578320241455037
      anchor_flight_fraction: 0.5452473031059806
      fault: null
      setting: none
      beta_deg: 82.0
      tau: 0.0
    - label: none v 1.9 tau~0.000 beta 82.00 deg v~ 1.738 T 231 ms p 2 seed 102
      stance_s: 0.07730477578933939
      flight_s: 0.15355976010791483
      template_speed_mps: 1.8999999999991644
      anchor_speed_mps: 1.8118040454785913
      anchor_flight_fraction: 0.5889965273721549
      fault: null
      setting: none
      beta_deg: 82.0
      tau: 0.0
    - label: none v 1.9 tau~0.000 beta 79.58 deg v~ 1.650 T 163 ms p 4 seed 101
      stance_s: 0.07731952932164286
      flight_s: 0.08544209800476538
      template_speed_mps: 1.9000000000000012
      anchor_speed_mps: 1.9777433664315727
      anchor_flight_fraction: 0.6790804841859743
      fault: null
      setting: none
      beta_deg: 79.58192316484336
      tau: 0.0
    - label: none v 1.9 tau~0.000 beta 79.58 deg v~ 1.650 T 163 ms p 4 seed 102
      stance_s: 0.07731952932164286
      flight_s: 0.08544209800476538
      template_speed_mps: 1.9000000000000012
      anchor_speed_mps: 2.052196411269322
      anchor_flight_fraction: 0.6152284103142976
      fault: null
      setting: none
      beta_deg: 79.58192316484336
      tau: 0.0
    - label: none v 1.9 tau~0.000 beta 81.12 deg v~ 1.700 T 205 ms p 2 seed 101
      stance_s: 0.07752112990222668
      flight_s: 0.1279178851621111
      template_speed_mps: 1.8999999999999988
      anchor_speed_mps: 1.7678721543307083
      anchor_flight_fraction: 0.5752013754602959
      fault: null
      setting: none
      beta_deg: 81.1176395498013
      tau: 0.0
    - label: none v 1.9 tau~0.000 beta 81.12 deg v~ 1.700 T 205 ms p 2 seed 102
      stance_s: 0.07752112990222668
      flight_s: 0.1279178851621111
      template_speed_mps: 1.8999999999999988
      anchor_speed_mps: 1.6723033235889193
      anchor_flight_fraction: 0.5342567677062091
      fault: null
      setting: none
      beta_deg: 81.1176395498013
      tau: 0.0
    - label: none v 2 tau~0.000 beta 79.00 deg v~ 1.708 T 131 ms p 4 seed 101
      stance_s: 0.07458336138317193
      flight_s: 0.05608235700207038
      template_speed_mps: 1.9999999999999836
      anchor_speed_mps: 2.3871500905205845
      anchor_flight_fraction: 0.6021896425486004
      fault: null
      setting: none
      beta_deg: 79.0
      tau: 0.0
    - label: none v 2 tau~0.000 beta 79.00 deg v~ 1.708 T 131 ms p 4 seed 102
      stance_s: 0.07458336138317193
      flight_s: 0.05608235700207038
      template_speed_mps: 1.9999999999999836
      anchor_speed_mps: 2.417262040006889
      anchor_flight_fraction: 0.6302926092298242
      fault: null
      setting: none
      beta_deg: 79.0
      tau: 0.0
    - label: none v 2 tau~0.000 beta 80.00 deg v~ 1.726 T 155 ms p 4 seed 101
      stance_s: 0.07538638864075463
      flight_s: 0.07915722200510321
      template_speed_mps: 1.9999999999996478
      anchor_speed_mps: 2.0105817074553745
      anchor_flight_fraction: 0.4757170203213361
      fault: null
      setting: none
      beta_deg: 80.0
      tau: 0.0
    - label: none v 2 tau~0.000 beta 80.00 deg v~ 1.726 T 155 ms p 4 seed 102
      stance_s: 0.07538638864075463
      flight_s: 0.07915722200510321
      template_speed_mps: 1.9999999999996478
      anchor_speed_mps: 2.1061190046265756
      anchor_flight_fraction: 0.6535181770237234
      fault: null
      setting: none
      beta_deg: 80.0
      tau: 0.0
    - label: none v 2 tau~0.000 beta 81.00 deg v~ 1.751 T 180 ms p 2 seed 101
      stance_s: 0.07588092234103722
      flight_s: 0.10422490908626476
      template_speed_mps: 2.0000000000000004
      anchor_speed_mps: 1.7134644872239124
      anchor_flight_fraction: 0.6714328344890257
      fault: null
      setting: none
      beta_deg: 81.0
      tau: 0.0
    - label: none v 2 tau~0.000 beta 81.00 deg v~ 1.751 T 180 ms p 2 seed 102
      stance_s: 0.07588092234103722
      flight_s: 0.10422490908626476
      template_speed_mps: 2.0000000000000004
      anchor_speed_mps: 1.7539025573020564
      anchor_flight_fraction: 0.6068271875591409
      fault: null
      setting: none
      beta_deg: 81.0
      tau: 0.0
    - label: none v 2 tau~0.000 beta 82.00 deg v~ 1.783 T 207 ms p 2 seed 101
      stance_s: 0.07606724123058727
      flight_s: 0.13093452756671048
      template_speed_mps: 1.9999999999996625
      anchor_speed_mps: 1.6739278520079182
      anchor_flight_fraction: 0.6579464957782876
      fault: null
      setting: none
      beta_deg: 82.0
      tau: 0.0
    - label: none v 2 tau~0.000 beta 82.00 deg v~ 1.783 T 207 ms p 2 seed 102
      stance_s: 0.07606724123058727
      flight_s: 0.13093452756671048
      template_speed_mps: 1.9999999999996625
      anchor_speed_mps: 1.6577604542038444
      anchor_flight_fraction: 0.45687762851219843
      fault: null
      setting: none
      beta_deg: 82.0
      tau: 0.0
    - label: none v 2 tau~0.000 beta 83.00 deg v~ 1.824 T 235 ms p 2 seed 101
      stance_s: 0.07594178409555885
      flight_s: 0.15896618445260546
      template_speed_mps: 1.9999999999993316
      anchor_speed_mps: 1.7192951256840683
      anchor_flight_fraction: 0.6894439994978591
      fault: null
      setting: none
      beta_deg: 83.0
      tau: 0.0
    - label: none v 2 tau~0.000 beta 83.00 deg v~ 1.824 T 235 ms p 2 seed 102
      stance_s: 0.07594178409555885
      flight_s: 0.15896618445260546
      template_speed_mps: 1.9999999999993316
      anchor_speed_mps: 1.6222452079504759
      anchor_flight_fraction: 0.6425149209336936
      fault: null
      setting: none
      beta_deg: 83.0
      tau: 0.0
    - label: none v 2 tau~0.000 beta 84.00 deg v~ 1.873 T 264 ms p 2 seed 101
      stance_s: 0.07549590318700876
      flight_s: 0.1880442718802352
      template_speed_mps: 1.999999999998069
      anchor_speed_mps: 1.406498678518534
      anchor_flight_fraction: 0.6730607379401478
      fault: null
      setting: none
      beta_deg: 84.0
      tau: 0.0
    - label: none v 2 tau~0.000 beta 84.00 deg v~ 1.873 T 264 ms p 2 seed 102
      stance_s: 0.07549590318700876
      flight_s: 0.1880442718802352
      template_speed_mps: 1.999999999998069
      anchor_speed_mps: 1.2692600466745874
      anchor_flight_fraction: 0.6472251791402933
      fault: null
      setting: none
      beta_deg: 84.0
      tau: 0.0
    - label: none v 2 tau~0.000 beta 82.43 deg v~ 1.800 T 219 ms p 2 seed 101
      stance_s: 0.07605162634886982
      flight_s: 0.1429132036411971
      template_speed_mps: 2.0000000000000018
      anchor_speed_mps: 1.8874519777875387
      anchor_flight_fraction: 0.5580703109341731
      fault: null
      setting: none
      beta_deg: 82.43249948128297
      tau: 0.0
    - label: none v 2 tau~0.000 beta 82.43 deg v~ 1.800 T 219 ms p 2 seed 102
      stance_s: 0.07605162634886982
      flight_s: 0.1429132036411971
      template_speed_mps: 2.0000000000000018
      anchor_speed_mps: 1.5135477979805296
      anchor_flight_fraction: 0.622231946647253
      fault: null
      setting: none
      beta_deg: 82.43249948128297
      tau: 0.0
    - label: none v 2 tau~0.000 beta 83.55 deg v~ 1.850 T 251 ms p 2 seed 101
      stance_s: 0.07573576242784807
      flight_s: 0.17492172398907363
      template_speed_mps: 1.9999999999999993
      anchor_speed_mps: 1.490223558547824
      anchor_flight_fraction: 0.687999041418817
      fault: null
      setting: none
      beta_deg: 83.55262323478937
      tau: 0.0
    - label: none v 2 tau~0.000 beta 83.55 deg v~ 1.850 T 251 ms p 2 seed 102
      stance_s: 0.07573576242784807
      flight_s: 0.17492172398907363
      template_speed_mps: 1.9999999999999993
      anchor_speed_mps: 1.4664979789256312
      anchor_flight_fraction: 0.6134390869784139
      fault: null
      setting: none
      beta_deg: 83.55262323478937
      tau: 0.0
    - label: none v 2.1 tau~0.000 beta 80.00 deg v~ 1.797 T 139 ms p 4 seed 101
      stance_s: 0.07307181101651095
      flight_s: 0.06551962634778843
      template_speed_mps: 2.1000000000000005
      anchor_speed_mps: 2.3055631352751056
      anchor_flight_fraction: 0.6033270565513051
      fault: null
      setting: none
      beta_deg: 80.0
      tau: 0.0
    - label: none v 2.1 tau~0.000 beta 80.00 deg v~ 1.797 T 139 ms p 4 seed 102
      stance_s: 0.07307181101651095
      flight_s: 0.06551962634778843
      template_speed_mps: 2.1000000000000005
      anchor_speed_mps: 1.8744324833329638
      anchor_flight_fraction: 0.6558284282979057
      fault: null
      setting: none
      beta_deg: 80.0
      tau: 0.0
    - label: none v 2.1 tau~0.000 beta 81.00 deg v~ 1.815 T 162 ms p 3 seed 101
      stance_s: 0.07390092351502034
      flight_s: 0.08770194827812959
      template_speed_mps: 2.0999999999999415
      anchor_speed_mps: 2.3986611320796802
      anchor_flight_fraction: 0.6363176648502855
      fault: null
      setting: none
      beta_deg: 81.0
      tau: 0.0
    - label: none v 2.1 tau~0.000 beta 81.00 deg v~ 1.815 T 162 ms p 3 seed 102
      stance_s: 0.07390092351502034
      flight_s: 0.08770194827812959
      template_speed_mps: 2.0999999999999415
      anchor_speed_mps: 2.418096232832615
      anchor_flight_fraction: 0.6735517717229137
      fault: null
      setting: none
      beta_deg: 81.0
      tau: 0.0
    - label: none v 2.1 tau~0.000 beta 82.00 deg v~ 1.840 T 186 ms p 2 seed 101
      stance_s: 0.07444409906220067
      flight_s: 0.11182831576680305
      template_speed_mps: 2.0999999999999654
      anchor_speed_mps: 1.872459218436334
      anchor_flight_fraction: 0.5934416610477765
      fault: null
      setting: none
      beta_deg: 82.0
      tau: 0.0
    - label: none v 2.1 tau~0.000 beta 82.00 deg v~ 1.840 T 186 ms p 2 seed 102
      stance_s: 0.07444409906220067
      flight_s: 0.11182831576680305
      template_speed_mps: 2.0999999999999654
      anchor_speed_mps: 1.5628251088064578
      anchor_flight_fraction: 0.6304994813083072
      fault: null
      setting: none
      beta_deg: 82.0
      tau: 0.0
    - label: none v 2.1 tau~0.000 beta 83.00 deg v~ 1.872 T 212 ms p 2 seed 101
      stance_s: 0.07469206279608098
      flight_s: 0.13764755503615853
      template_speed_mps: 2.0999999999998153
      anchor_speed_mps: 1.5406114392430972
      anchor_flight_fraction: 0.5401179144696255
      fault: null
      setting: none
      beta_deg: 83.0
      tau: 0.0
    - label: none v 2.1 tau~0.000 beta 83.00 deg v~ 1.872 T 212 ms p 2 seed 102
      stance_s: 0.07469206279608098
      flight_s: 0.13764755503615853
      template_speed_mps: 2.0999999999998153
      anchor_speed_mps: 1.6415311238266994
      anchor_flight_fraction: 0.6333578362505197
      fault: null
      setting: none
      beta_deg: 83.0
      tau: 0.0
    - label: none v 2.1 tau~0.000 beta 84.00 deg v~ 1.911 T 240 ms p 2 seed 101
      stance_s: 0.07463278973868298
      flight_s: 0.16491529872955474
      template_speed_mps: 2.099999999999944
      anchor_speed_mps: 1.5836901678579336
      anchor_flight_fraction: 0.6892308470041059
      fault: null
      setting: none
      beta_deg: 84.0
      tau: 0.0
    - label: none v 2.1 tau~0.000 beta 84.00 deg v~ 1.911 T 240 ms p 2 seed 102
      stance_s: 0.07463278973868298
      flight_s: 0.16491529872955474
      template_speed_mps: 2.099999999999944
      anchor_speed_mps: 1.5280853380409452
      anchor_flight_fraction: 0.6170904832714631
      fault: null
      setting: none
      beta_deg: 84.0
      tau: 0.0
    - label: none v 2.1 tau~0.000 beta 85.00 deg v~ 1.958 T 268 ms p 2 seed 101
      stance_s: 0.07425019428754927
      flight_s: 0.19340914566868825
      template_speed_mps: 2.099999999999957
      anchor_speed_mps: 1.4509892141116691
      anchor_flight_fraction: 0.6346021237198387
      fault: null
      setting: none
      beta_deg: 85.0
      tau: 0.0
    - label: none v 2.1 tau~0.000 beta 85.00 deg v~ 1.958 T 268 ms p 2 seed 102
      stance_s: 0.07425019428754927
      flight_s: 0.19340914566868825
      template_speed_mps: 2.099999999999957
      anchor_speed_mps: 1.370531976095364
      anchor_flight_fraction: 0.6567734302697501
      fault: null
      setting: none
      beta_deg: 85.0
      tau: 0.0
    - label: none v 2.1 tau~0.000 beta 86.00 deg v~ 2.013 T 296 ms p 2 seed 101
      stance_s: 0.07352338802164532
      flight_s: 0.2229382167282362
      template_speed_mps: 2.0999999999989676
      anchor_speed_mps: 1.148798585570007
      anchor_flight_fraction: 0.5663616806574141
      fault: null
      setting: none
      beta_deg: 86.0
      tau: 0.0
    - label: none v 2.1 tau~0.000 beta 86.00 deg v~ 2.013 T 296 ms p 2 seed 102
      stance_s: 0.07352338802164532
      flight_s: 0.2229382167282362
      template_speed_mps: 2.0999999999989676
      anchor_speed_mps: 1.179436949235777
      anchor_flight_fraction: 0.5807918033128944
      fault: null
      setting: none
      beta_deg: 86.0
      tau: 0.0
    - label: none v 2.1 tau~0.000 beta 80.20 deg v~ 1.800 T 143 ms p 6 seed 101
      stance_s: 0.07326157023009534
      flight_s: 0.06982333660697465
      template_speed_mps: 2.0999999999999988
      anchor_speed_mps: 2.291014761398911
      anchor_flight_fraction: 0.5734566662611167
      fault: null
      setting: none
      beta_deg: 80.20160036030067
      tau: 0.0
    - label: none v 2.1 tau~0.000 beta 80.20 deg v~ 1.800 T 143 ms p 6 seed 102
      stance_s: 0.07326157023009534
      flight_s: 0.06982333660697465
      template_speed_mps: 2.0999999999999988
      anchor_speed_mps: 2.507966439418239
      anchor_flight_fraction: 0.6476239816134534
      fault: null
      setting: none
      beta_deg: 80.20160036030067
      tau: 0.0
    - label: none v 2.1 tau~0.000 beta 82.34 deg v~ 1.850 T 195 ms p 2 seed 101
      stance_s: 0.07456309524913733
      flight_s: 0.12051903882196807
      template_speed_mps: 2.0999999999999988
      anchor_speed_mps: 1.8314817012955074
      anchor_flight_fraction: 0.6845160525546229
      fault: null
      setting: none
      beta_deg: 82.34350121540993
      tau: 0.0
    - label: none v 2.1 tau~0.000 beta 82.34 deg v~ 1.850 T 195 ms p 2 seed 102
      stance_s: 0.07456309524913733
      flight_s: 0.12051903882196807
      template_speed_mps: 2.0999999999999988
      anchor_speed_mps: 1.8512354790400556
      anchor_flight_fraction: 0.6389362891130312
      fault: null
      setting: none
      beta_deg: 82.34350121540993
      tau: 0.0
    - label: none v 2.1 tau~0.000 beta 83.74 deg v~ 1.900 T 232 ms p 2 seed 101
      stance_s: 0.07467914512631557
      flight_s: 0.15758155713143712
      template_speed_mps: 2.1
      anchor_speed_mps: 1.591815034486748
      anchor_flight_fraction: 0.5833930031447415
      fault: null
      setting: none
      beta_deg: 83.73573416079732
      tau: 0.0
    - label: none v 2.1 tau~0.000 beta 83.74 deg v~ 1.900 T 232 ms p 2 seed 102
      stance_s: 0.07467914512631557
      flight_s: 0.15758155713143712
      template_speed_mps: 2.1
      anchor_speed_mps: 1.4966801433541128
      anchor_flight_fraction: 0.5066547767388179
      fault: null
      setting: none
      beta_deg: 83.73573416079732
      tau: 0.0
    - label: none v 2.1 tau~0.000 beta 84.84 deg v~ 1.950 T 263 ms p 2 seed 101
      stance_s: 0.07433557870888396
      flight_s: 0.18868039087161673
      template_speed_mps: 2.0999999999999988
      anchor_speed_mps: 1.4715943280682713
      anchor_flight_fraction: 0.6878466150969947
      fault: null
      setting: none
      beta_deg: 84.83668740361212
      tau: 0.0
    - label: none v 2.1 tau~0.000 beta 84.84 deg v~ 1.950 T 263 ms p 2 seed 102
      stance_s: 0.07433557870888396
      flight_s: 0.18868039087161673
      template_speed_mps: 2.0999999999999988
      anchor_speed_mps: 1.04649675951051
      anchor_flight_fraction: 0.48856827921824336
      fault: null
      setting: none
      beta_deg: 84.83668740361212
      tau: 0.0
    - label: none v 2.1 tau~0.000 beta 85.78 deg v~ 2.000 T 290 ms p 2 seed 101
      stance_s: 0.07371683065174069
      flight_s: 0.21626156890340617
      template_speed_mps: 2.0999999999999965
      anchor_speed_mps: 1.1777455411183357
      anchor_flight_fraction: 0.5671262692724334
      fault: null
      setting: none
      beta_deg: 85.77664883611037
      tau: 0.0
    - label: none v 2.1 tau~0.000 beta 85.78 deg v~ 2.000 T 290 ms p 2 seed 102
      stance_s: 0.07371683065174069
      flight_s: 0.21626156890340617
      template_speed_mps: 2.0999999999999965
      anchor_speed_mps: 1.1808274422618859
      anchor_flight_fraction: 0.5717827978584615
      fault: null
      setting: none
      beta_deg: 85.77664883611037
      tau: 0.0
