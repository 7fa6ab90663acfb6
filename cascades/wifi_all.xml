<?xml version="1.0"?>
<opencv_storage>
<cascade>
  <stageType>BOOST</stageType>
  <featureType>HAAR</featureType>
  <height>22</height>
  <width>50</width>
  <stageParams>
    <boostType>GAB</boostType>
    <minHitRate>9.9500000000000000e-01</minHitRate>
    <maxFalseAlarm>5.0000000000000000e-01</maxFalseAlarm>
    <weightTrimRate>9.4999999999999996e-01</weightTrimRate>
    <maxDepth>1</maxDepth>
    <maxWeakCount>100</maxWeakCount></stageParams>
  <featureParams>
    <maxCatCount>0</maxCatCount>
    <featSize>1</featSize>
    <mode>ALL</mode></featureParams>
  <stageNum>18</stageNum>
  <stages>
    <_>
      <maxWeakCount>3</maxWeakCount>
      <stageThreshold>-1.0454707145690918e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 0 4.9768481403589249e-03</internalNodes>
          <leafValues>
            -8.4674328565597534e-01 7.1191900968551636e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1 -7.4742250144481659e-03</internalNodes>
          <leafValues>
            6.1197757720947266e-01 -8.9368939399719238e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 2 -7.2457268834114075e-02</internalNodes>
          <leafValues>
            6.9496202468872070e-01 -7.2250425815582275e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>3</maxWeakCount>
      <stageThreshold>-1.0906646251678467e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 3 1.4477906748652458e-02</internalNodes>
          <leafValues>
            -7.4409818649291992e-01 8.3740699291229248e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 2.5440985336899757e-03</internalNodes>
          <leafValues>
            -8.9662361145019531e-01 5.7974022626876831e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 5 -5.7909423485398293e-03</internalNodes>
          <leafValues>
            5.5005711317062378e-01 -9.5186585187911987e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>5</maxWeakCount>
      <stageThreshold>-7.9744839668273926e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 6 1.2099355459213257e-02</internalNodes>
          <leafValues>
            -7.3212260007858276e-01 5.7640749216079712e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 7 -8.5907774046063423e-03</internalNodes>
          <leafValues>
            5.9124678373336792e-01 -6.7611646652221680e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 8 1.3156907632946968e-02</internalNodes>
          <leafValues>
            -4.4608923792839050e-01 7.2735393047332764e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 9 -2.8133280575275421e-02</internalNodes>
          <leafValues>
            3.7097576260566711e-01 -8.6225682497024536e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 10 -1.0018276050686836e-02</internalNodes>
          <leafValues>
            6.8590414524078369e-01 -4.8044529557228088e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>4</maxWeakCount>
      <stageThreshold>-1.3903245925903320e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 11 2.9233574867248535e-02</internalNodes>
          <leafValues>
            -6.7254638671875000e-01 8.3119058609008789e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 12 -3.0495908111333847e-02</internalNodes>
          <leafValues>
            6.9065707921981812e-01 -5.6983178853988647e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 13 1.5826690942049026e-03</internalNodes>
          <leafValues>
            -7.1553099155426025e-01 5.3008472919464111e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 14 -2.1595615893602371e-02</internalNodes>
          <leafValues>
            5.6758451461791992e-01 -5.0065112113952637e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>5</maxWeakCount>
      <stageThreshold>-1.1675574779510498e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 15 -4.8828134313225746e-03</internalNodes>
          <leafValues>
            5.7669901847839355e-01 -7.9435366392135620e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 16 5.7218022644519806e-02</internalNodes>
          <leafValues>
            -5.5626326799392700e-01 7.3967903852462769e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 17 -1.7723224591463804e-03</internalNodes>
          <leafValues>
            5.7974028587341309e-01 -4.9137604236602783e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 18 -1.3450030237436295e-02</internalNodes>
          <leafValues>
            4.2266219854354858e-01 -7.7708625793457031e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 19 3.3546511549502611e-03</internalNodes>
          <leafValues>
            -8.1934297084808350e-01 3.3834430575370789e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>5</maxWeakCount>
      <stageThreshold>-1.8853697776794434e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 20 -4.4215593487024307e-02</internalNodes>
          <leafValues>
            6.7419964075088501e-01 -7.6332622766494751e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 21 -1.9616652280092239e-03</internalNodes>
          <leafValues>
            6.2815248966217041e-01 -5.2000552415847778e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 22 -4.3823034502565861e-04</internalNodes>
          <leafValues>
            4.9011972546577454e-01 -6.1783730983734131e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 23 -5.7628955692052841e-02</internalNodes>
          <leafValues>
            5.6333190202713013e-01 -4.7443455457687378e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 24 -2.4753245525062084e-03</internalNodes>
          <leafValues>
            4.8888117074966431e-01 -6.1772322654724121e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>5</maxWeakCount>
      <stageThreshold>-1.5692901611328125e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 25 1.0620210319757462e-02</internalNodes>
          <leafValues>
            -8.0314737558364868e-01 6.2308543920516968e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 26 9.5959845930337906e-03</internalNodes>
          <leafValues>
            -6.1999380588531494e-01 6.7220968008041382e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 27 -1.4194505289196968e-02</internalNodes>
          <leafValues>
            6.6551542282104492e-01 -5.1784229278564453e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 28 -3.0958664137870073e-03</internalNodes>
          <leafValues>
            5.7654118537902832e-01 -4.9247643351554871e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 29 -2.1936481352895498e-03</internalNodes>
          <leafValues>
            4.7541889548301697e-01 -5.6206303834915161e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>5</maxWeakCount>
      <stageThreshold>-1.1910417079925537e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 30 7.8590691089630127e-02</internalNodes>
          <leafValues>
            -5.9371614456176758e-01 5.0882077217102051e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 31 -4.3768472969532013e-03</internalNodes>
          <leafValues>
            2.9877388477325439e-01 -8.6974662542343140e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 32 -5.1947586238384247e-02</internalNodes>
          <leafValues>
            3.7133106589317322e-01 -5.7196110486984253e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 33 -1.1674687266349792e-03</internalNodes>
          <leafValues>
            4.5015835762023926e-01 -5.5486494302749634e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 34 2.2053936496376991e-02</internalNodes>
          <leafValues>
            2.3072665929794312e-01 -9.6309942007064819e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>6</maxWeakCount>
      <stageThreshold>-8.9932382106781006e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 35 7.0788830518722534e-02</internalNodes>
          <leafValues>
            -6.2162160873413086e-01 5.3488373756408691e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 36 -2.0330203697085381e-03</internalNodes>
          <leafValues>
            4.2221614718437195e-01 -6.9433158636093140e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 37 4.8948796465992928e-03</internalNodes>
          <leafValues>
            -8.1418156623840332e-01 3.1462246179580688e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 -3.0615221709012985e-02</internalNodes>
          <leafValues>
            4.4975066184997559e-01 -4.9831569194793701e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 39 -7.2726383805274963e-03</internalNodes>
          <leafValues>
            2.2611255943775177e-01 -8.9428746700286865e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 40 -3.6700718104839325e-02</internalNodes>
          <leafValues>
            4.6138677000999451e-01 -5.7385629415512085e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>7</maxWeakCount>
      <stageThreshold>-1.1524729728698730e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 41 -8.9954689145088196e-02</internalNodes>
          <leafValues>
            5.8846253156661987e-01 -5.5501580238342285e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 42 -6.3215516274794936e-04</internalNodes>
          <leafValues>
            5.2289867401123047e-01 -4.7225141525268555e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 11 3.5630434751510620e-02</internalNodes>
          <leafValues>
            -5.0203680992126465e-01 5.0830876827239990e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 43 1.4506040606647730e-03</internalNodes>
          <leafValues>
            -5.4726117849349976e-01 4.7578907012939453e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 44 -1.4591008424758911e-02</internalNodes>
          <leafValues>
            6.7282146215438843e-01 -3.3788537979125977e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 45 -1.5050772577524185e-02</internalNodes>
          <leafValues>
            5.6710076332092285e-01 -3.4433189034461975e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 46 -1.2729048728942871e-02</internalNodes>
          <leafValues>
            5.9818375110626221e-01 -3.2817345857620239e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>6</maxWeakCount>
      <stageThreshold>-1.0831279754638672e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 47 1.0104852262884378e-03</internalNodes>
          <leafValues>
            -7.7640771865844727e-01 3.3932098746299744e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 48 -9.4091191887855530e-02</internalNodes>
          <leafValues>
            -9.0300881862640381e-01 2.0501706004142761e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 49 -8.5055865347385406e-03</internalNodes>
          <leafValues>
            1.4680026471614838e-01 -9.3085789680480957e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 50 2.3475484922528267e-03</internalNodes>
          <leafValues>
            -6.9403308629989624e-01 2.6005768775939941e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 51 -1.8100911751389503e-02</internalNodes>
          <leafValues>
            5.3654277324676514e-01 -4.3050503730773926e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 52 -1.5549508854746819e-02</internalNodes>
          <leafValues>
            5.5941540002822876e-01 -4.8809018731117249e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>9</maxWeakCount>
      <stageThreshold>-1.4979667663574219e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 53 -1.8011881038546562e-02</internalNodes>
          <leafValues>
            5.1376414299011230e-01 -3.8975599408149719e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 54 1.6232326626777649e-02</internalNodes>
          <leafValues>
            -3.1750950217247009e-01 6.1020964384078979e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 55 2.4804109707474709e-03</internalNodes>
          <leafValues>
            -6.8315833806991577e-01 3.0383795499801636e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 56 -1.9536626059561968e-03</internalNodes>
          <leafValues>
            3.4553405642509460e-01 -5.4021924734115601e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 57 -6.3487612642347813e-03</internalNodes>
          <leafValues>
            5.5286049842834473e-01 -3.3623003959655762e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 58 -7.3509970679879189e-03</internalNodes>
          <leafValues>
            4.9771460890769958e-01 -3.6490869522094727e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 59 -3.1722985208034515e-02</internalNodes>
          <leafValues>
            5.0206947326660156e-01 -3.8384085893630981e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 60 -4.1973711922764778e-03</internalNodes>
          <leafValues>
            2.3957377672195435e-01 -8.6912435293197632e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 61 9.6029294654726982e-03</internalNodes>
          <leafValues>
            -7.2603011131286621e-01 3.5036298632621765e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>8</maxWeakCount>
      <stageThreshold>-1.4156854152679443e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 62 2.2859601303935051e-03</internalNodes>
          <leafValues>
            -7.1514892578125000e-01 2.9157134890556335e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 63 1.4153886586427689e-02</internalNodes>
          <leafValues>
            2.7370584011077881e-01 -8.2189601659774780e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 64 -3.7747681140899658e-02</internalNodes>
          <leafValues>
            4.1522812843322754e-01 -4.5846170186996460e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 65 -1.5511437086388469e-03</internalNodes>
          <leafValues>
            2.4874083697795868e-01 -7.3572522401809692e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 66 -4.7870306298136711e-03</internalNodes>
          <leafValues>
            1.7823345959186554e-01 -8.4149861335754395e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 67 5.9385993517935276e-04</internalNodes>
          <leafValues>
            1.4997182786464691e-01 -8.7361162900924683e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 68 2.4826915469020605e-03</internalNodes>
          <leafValues>
            -6.9430136680603027e-01 2.1463418006896973e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 69 -8.8401492685079575e-03</internalNodes>
          <leafValues>
            4.4685184955596924e-01 -3.9842537045478821e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>10</maxWeakCount>
      <stageThreshold>-1.1918087005615234e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 70 -5.9353191405534744e-02</internalNodes>
          <leafValues>
            4.1415095329284668e-01 -4.6702128648757935e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 71 1.7270419746637344e-02</internalNodes>
          <leafValues>
            -3.8682737946510315e-01 4.9100005626678467e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 72 1.3619873207062483e-03</internalNodes>
          <leafValues>
            -6.7431902885437012e-01 2.8534293174743652e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 73 -1.2822828721255064e-03</internalNodes>
          <leafValues>
            2.0471780002117157e-01 -7.6451665163040161e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 74 -1.0056007653474808e-02</internalNodes>
          <leafValues>
            4.3904325366020203e-01 -3.7174096703529358e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 75 -3.4872009418904781e-03</internalNodes>
          <leafValues>
            2.0498752593994141e-01 -6.9753229618072510e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 76 -1.0914446320384741e-03</internalNodes>
          <leafValues>
            3.3304670453071594e-01 -4.4735032320022583e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 77 -1.2055363506078720e-02</internalNodes>
          <leafValues>
            4.3916305899620056e-01 -3.6963418126106262e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 78 -9.3470269348472357e-04</internalNodes>
          <leafValues>
            -7.3730897903442383e-01 2.2587969899177551e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 79 -8.5114093963056803e-04</internalNodes>
          <leafValues>
            -7.6896595954895020e-01 1.7210926115512848e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>8</maxWeakCount>
      <stageThreshold>-1.5288250446319580e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 80 4.9030650407075882e-03</internalNodes>
          <leafValues>
            -3.8475751876831055e-01 4.5395094156265259e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 81 -3.3029090613126755e-02</internalNodes>
          <leafValues>
            4.7394838929176331e-01 -3.7093400955200195e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 82 -6.4245015382766724e-03</internalNodes>
          <leafValues>
            -7.3932147026062012e-01 2.1635700762271881e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 83 -2.4124397896230221e-03</internalNodes>
          <leafValues>
            1.7108285427093506e-01 -7.0173370838165283e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 84 -7.4381288141012192e-04</internalNodes>
          <leafValues>
            2.9069170355796814e-01 -5.2784186601638794e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 85 -5.2419048734009266e-04</internalNodes>
          <leafValues>
            3.4897822141647339e-01 -4.6313625574111938e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 86 -3.0568528454750776e-03</internalNodes>
          <leafValues>
            3.0329075455665588e-01 -5.7210594415664673e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 87 8.7061378872022033e-04</internalNodes>
          <leafValues>
            -4.3956679105758667e-01 3.9993053674697876e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>9</maxWeakCount>
      <stageThreshold>-1.2522125244140625e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 88 1.7319764941930771e-02</internalNodes>
          <leafValues>
            -4.9902406334877014e-01 3.1140884757041931e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 89 7.3008900508284569e-03</internalNodes>
          <leafValues>
            -3.4325528144836426e-01 5.0344634056091309e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 90 -2.5943412911146879e-03</internalNodes>
          <leafValues>
            1.6670608520507812e-01 -8.5947155952453613e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 91 4.3334664951544255e-05</internalNodes>
          <leafValues>
            1.6364796459674835e-01 -6.9716805219650269e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 92 -2.7830744162201881e-02</internalNodes>
          <leafValues>
            2.7613106369972229e-01 -5.1135605573654175e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 93 3.3394782803952694e-04</internalNodes>
          <leafValues>
            1.5479458868503571e-01 -9.0160501003265381e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 94 -1.9742152653634548e-03</internalNodes>
          <leafValues>
            2.7605673670768738e-01 -4.9567991495132446e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 95 3.0329333618283272e-02</internalNodes>
          <leafValues>
            -2.8186774253845215e-01 5.3688716888427734e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 96 -1.5081292949616909e-03</internalNodes>
          <leafValues>
            4.6715080738067627e-01 -3.4303051233291626e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>11</maxWeakCount>
      <stageThreshold>-1.1700478792190552e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 97 -4.1738774627447128e-02</internalNodes>
          <leafValues>
            2.6624581217765808e-01 -5.4858452081680298e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 98 3.7350651109591126e-04</internalNodes>
          <leafValues>
            -3.3367511630058289e-01 3.7095347046852112e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 99 2.0036168396472931e-02</internalNodes>
          <leafValues>
            -1.4213547110557556e-01 8.8526093959808350e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 100 1.3053477741777897e-02</internalNodes>
          <leafValues>
            -4.7485101222991943e-01 2.9843541979789734e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 101 -4.5646904036402702e-03</internalNodes>
          <leafValues>
            2.7982315421104431e-01 -4.2368894815444946e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 102 -8.2335248589515686e-04</internalNodes>
          <leafValues>
            2.5143995881080627e-01 -5.5834621191024780e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 103 -2.4813285563141108e-03</internalNodes>
          <leafValues>
            -9.1761565208435059e-01 1.3451541960239410e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 104 -8.2452651113271713e-03</internalNodes>
          <leafValues>
            -8.1602126359939575e-01 1.1935544759035110e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 105 6.0779061168432236e-03</internalNodes>
          <leafValues>
            -2.4082690477371216e-01 5.6677311658859253e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 106 -9.2154077719897032e-04</internalNodes>
          <leafValues>
            3.0982986092567444e-01 -4.0368193387985229e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 107 -1.0719028301537037e-02</internalNodes>
          <leafValues>
            5.6360077857971191e-01 -2.4390794336795807e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>12</maxWeakCount>
      <stageThreshold>-1.2643663883209229e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 108 -3.8758940994739532e-02</internalNodes>
          <leafValues>
            2.9970821738243103e-01 -4.4909432530403137e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 109 -4.3954525608569384e-04</internalNodes>
          <leafValues>
            2.5476241111755371e-01 -4.9247089028358459e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 110 3.3185619395226240e-04</internalNodes>
          <leafValues>
            -4.9541208148002625e-01 2.9514193534851074e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 111 -2.1704600658267736e-04</internalNodes>
          <leafValues>
            3.4939193725585938e-01 -4.0414139628410339e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 112 2.6719111949205399e-02</internalNodes>
          <leafValues>
            -2.6911133527755737e-01 4.4474276900291443e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 113 6.1472074594348669e-04</internalNodes>
          <leafValues>
            1.5395085513591766e-01 -8.3887660503387451e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 114 7.6231784187257290e-03</internalNodes>
          <leafValues>
            -6.2599563598632812e-01 1.8435744941234589e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 115 2.7733858674764633e-02</internalNodes>
          <leafValues>
            -5.3421884775161743e-01 2.1770505607128143e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 116 -1.8484807515051216e-04</internalNodes>
          <leafValues>
            3.4648758172988892e-01 -3.8426032662391663e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 117 4.6060932800173759e-03</internalNodes>
          <leafValues>
            -2.9669576883316040e-01 3.9914885163307190e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 118 -6.2633649213239551e-04</internalNodes>
          <leafValues>
            1.6962973773479462e-01 -8.0010354518890381e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 119 -4.5205408241599798e-05</internalNodes>
          <leafValues>
            -4.6272206306457520e-01 2.7454861998558044e-01</leafValues></_></weakClassifiers></_></stages>
  <features>
    <_>
      <rects>
        <_>
          7 20 37 2 -1.</_>
        <_>
          7 21 37 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 3 23 4 -1.</_>
        <_>
          18 5 23 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 18 19 -1.</_>
        <_>
          9 2 9 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          39 6 10 12 -1.</_>
        <_>
          44 6 5 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 20 36 2 -1.</_>
        <_>
          8 21 36 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 3 15 6 -1.</_>
        <_>
          13 6 15 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 18 38 4 -1.</_>
        <_>
          7 20 38 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 10 6 -1.</_>
        <_>
          5 8 5 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          40 1 10 10 -1.</_>
        <_>
          40 1 5 5 2.</_>
        <_>
          45 6 5 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 26 8 -1.</_>
        <_>
          12 4 26 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          29 5 6 9 -1.</_>
        <_>
          31 7 2 9 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          40 7 10 14 -1.</_>
        <_>
          45 7 5 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 14 14 -1.</_>
        <_>
          7 0 7 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          28 20 14 2 -1.</_>
        <_>
          28 21 14 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 44 5 -1.</_>
        <_>
          16 1 22 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 17 14 2 -1.</_>
        <_>
          7 17 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          34 4 16 13 -1.</_>
        <_>
          42 4 8 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 0 17 2 -1.</_>
        <_>
          14 1 17 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 5 41 6 -1.</_>
        <_>
          7 8 41 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 20 39 2 -1.</_>
        <_>
          0 21 39 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 18 17 -1.</_>
        <_>
          9 4 9 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 0 25 4 -1.</_>
        <_>
          17 1 25 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 4 8 3 -1.</_>
        <_>
          15 5 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 32 12 -1.</_>
        <_>
          16 1 16 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          36 13 4 9 -1.</_>
        <_>
          36 16 4 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 4 14 18 -1.</_>
        <_>
          20 13 14 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 20 36 2 -1.</_>
        <_>
          6 21 36 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          34 3 16 14 -1.</_>
        <_>
          38 3 8 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 0 21 2 -1.</_>
        <_>
          15 1 21 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 4 23 3 -1.</_>
        <_>
          13 5 23 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          34 0 16 21 -1.</_>
        <_>
          42 0 8 21 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          35 3 8 8 -1.</_>
        <_>
          35 7 8 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 21 13 -1.</_>
        <_>
          7 7 7 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 0 13 3 -1.</_>
        <_>
          19 1 13 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 1 25 9 -1.</_>
        <_>
          12 4 25 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          24 0 26 16 -1.</_>
        <_>
          37 0 13 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 6 15 4 -1.</_>
        <_>
          2 8 15 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 20 38 2 -1.</_>
        <_>
          3 21 38 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 12 14 7 -1.</_>
        <_>
          7 12 7 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 3 15 8 -1.</_>
        <_>
          9 7 15 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          32 8 18 12 -1.</_>
        <_>
          38 8 6 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 18 18 -1.</_>
        <_>
          9 3 9 18 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          22 8 3 8 -1.</_>
        <_>
          22 12 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 11 26 2 -1.</_>
        <_>
          15 12 26 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 12 13 -1.</_>
        <_>
          3 6 6 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 1 40 2 -1.</_>
        <_>
          14 1 20 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          27 7 6 8 -1.</_>
        <_>
          25 9 6 4 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          19 2 15 4 -1.</_>
        <_>
          19 3 15 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 1 21 10 -1.</_>
        <_>
          14 6 21 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          31 0 8 10 -1.</_>
        <_>
          31 5 8 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          36 18 9 4 -1.</_>
        <_>
          36 20 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 7 9 6 -1.</_>
        <_>
          24 10 3 6 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 0 12 10 -1.</_>
        <_>
          0 0 6 5 2.</_>
        <_>
          6 5 6 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 6 20 -1.</_>
        <_>
          4 2 3 20 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 14 18 6 -1.</_>
        <_>
          10 14 9 3 2.</_>
        <_>
          19 17 9 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          24 20 24 2 -1.</_>
        <_>
          24 21 24 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 0 21 3 -1.</_>
        <_>
          15 1 21 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 2 12 2 -1.</_>
        <_>
          14 2 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 17 40 3 -1.</_>
        <_>
          3 18 40 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 14 18 7 -1.</_>
        <_>
          8 14 6 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          24 3 14 4 -1.</_>
        <_>
          24 5 14 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          36 17 14 5 -1.</_>
        <_>
          43 17 7 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 9 15 10 -1.</_>
        <_>
          13 14 15 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 0 20 8 -1.</_>
        <_>
          15 2 20 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 16 14 -1.</_>
        <_>
          4 7 8 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          22 6 23 4 -1.</_>
        <_>
          22 8 23 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 3 23 8 -1.</_>
        <_>
          15 5 23 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 2 7 2 -1.</_>
        <_>
          18 3 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 20 22 2 -1.</_>
        <_>
          3 21 22 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          29 6 6 8 -1.</_>
        <_>
          27 8 6 4 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 0 44 7 -1.</_>
        <_>
          13 0 22 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          42 12 8 7 -1.</_>
        <_>
          46 12 4 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 18 5 4 -1.</_>
        <_>
          8 20 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 4 13 2 -1.</_>
        <_>
          13 5 13 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          27 0 15 11 -1.</_>
        <_>
          32 0 5 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 5 16 6 -1.</_>
        <_>
          7 8 16 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 0 10 4 -1.</_>
        <_>
          16 1 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          24 7 8 6 -1.</_>
        <_>
          26 9 4 6 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          13 12 31 3 -1.</_>
        <_>
          13 13 31 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 13 27 2 -1.</_>
        <_>
          15 14 27 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          34 4 10 2 -1.</_>
        <_>
          39 4 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          34 9 16 10 -1.</_>
        <_>
          38 9 8 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 1 16 8 -1.</_>
        <_>
          16 3 16 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 18 12 3 -1.</_>
        <_>
          7 18 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 19 24 3 -1.</_>
        <_>
          13 20 24 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 0 4 4 -1.</_>
        <_>
          17 1 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          36 14 5 8 -1.</_>
        <_>
          36 16 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          22 7 5 4 -1.</_>
        <_>
          22 7 5 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          31 1 16 7 -1.</_>
        <_>
          39 1 8 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 2 10 10 -1.</_>
        <_>
          6 2 5 5 2.</_>
        <_>
          11 7 5 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 3 10 4 -1.</_>
        <_>
          12 5 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 8 26 2 -1.</_>
        <_>
          10 9 26 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          32 4 18 18 -1.</_>
        <_>
          38 4 6 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 1 2 3 -1.</_>
        <_>
          21 2 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 28 3 -1.</_>
        <_>
          12 1 28 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 7 20 12 -1.</_>
        <_>
          15 11 20 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          24 12 4 3 -1.</_>
        <_>
          25 13 2 3 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 1 24 10 -1.</_>
        <_>
          12 1 12 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          29 8 6 2 -1.</_>
        <_>
          29 8 3 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          31 15 10 6 -1.</_>
        <_>
          31 15 5 3 2.</_>
        <_>
          36 18 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          38 17 12 4 -1.</_>
        <_>
          44 17 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 15 17 6 -1.</_>
        <_>
          0 17 17 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          25 4 12 3 -1.</_>
        <_>
          25 5 12 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 8 16 2 -1.</_>
        <_>
          17 9 16 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          29 3 5 8 -1.</_>
        <_>
          29 5 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 13 8 6 -1.</_>
        <_>
          10 13 4 3 2.</_>
        <_>
          14 16 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 11 3 -1.</_>
        <_>
          12 1 11 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 15 22 4 -1.</_>
        <_>
          15 17 22 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 6 10 14 -1.</_>
        <_>
          6 6 5 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 5 8 1 -1.</_>
        <_>
          11 5 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 11 40 3 -1.</_>
        <_>
          6 12 40 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          27 8 2 4 -1.</_>
        <_>
          27 10 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          40 1 10 14 -1.</_>
        <_>
          40 1 5 7 2.</_>
        <_>
          45 8 5 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 1 13 2 -1.</_>
        <_>
          18 2 13 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 20 45 2 -1.</_>
        <_>
          0 21 45 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 5 18 16 -1.</_>
        <_>
          16 13 18 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          25 7 1 10 -1.</_>
        <_>
          25 12 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 10 44 2 -1.</_>
        <_>
          6 11 44 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          22 4 11 4 -1.</_>
        <_>
          22 6 11 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 8 2 6 -1.</_>
        <_>
          20 8 1 6 2.</_></rects>
      <tilted>1</tilted></_></features></cascade>
</opencv_storage>
