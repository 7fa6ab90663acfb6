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
      <maxWeakCount>2</maxWeakCount>
      <stageThreshold>-2.7694332599639893e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 0 3.8887122645974159e-03</internalNodes>
          <leafValues>
            -8.6540025472640991e-01 7.3904985189437866e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1 1.5925861662253737e-03</internalNodes>
          <leafValues>
            -9.6650695800781250e-01 5.8845692873001099e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>2</maxWeakCount>
      <stageThreshold>-2.8600388765335083e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 2 -2.3443780839443207e-02</internalNodes>
          <leafValues>
            6.5043520927429199e-01 -7.3752999305725098e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 3 -5.9323683381080627e-03</internalNodes>
          <leafValues>
            4.6907255053520203e-01 -9.3643909692764282e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>3</maxWeakCount>
      <stageThreshold>-8.2766860723495483e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 4 2.8359530493617058e-02</internalNodes>
          <leafValues>
            -6.4288961887359619e-01 7.8654807806015015e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 5 -4.6697715297341347e-03</internalNodes>
          <leafValues>
            6.0973078012466431e-01 -8.7936252355575562e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 6 -7.6619540341198444e-03</internalNodes>
          <leafValues>
            6.9458353519439697e-01 -7.0297133922576904e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>4</maxWeakCount>
      <stageThreshold>-1.7026329040527344e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 7 -2.6556476950645447e-02</internalNodes>
          <leafValues>
            6.5322577953338623e-01 -8.2466065883636475e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 8 -7.7413851395249367e-03</internalNodes>
          <leafValues>
            7.2605144977569580e-01 -7.5358253717422485e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 9 -1.7006136476993561e-03</internalNodes>
          <leafValues>
            5.6789147853851318e-01 -8.1756311655044556e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 10 -2.7478601783514023e-02</internalNodes>
          <leafValues>
            6.0028666257858276e-01 -7.8646057844161987e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>4</maxWeakCount>
      <stageThreshold>-6.0295099020004272e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 11 8.3576682955026627e-03</internalNodes>
          <leafValues>
            -7.0891737937927246e-01 5.1151281595230103e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 12 6.0582971200346947e-03</internalNodes>
          <leafValues>
            -8.8487088680267334e-01 4.2313992977142334e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 13 -8.6337393149733543e-03</internalNodes>
          <leafValues>
            5.2299803495407104e-01 -6.8919390439987183e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 14 -1.1930700391530991e-02</internalNodes>
          <leafValues>
            4.6783924102783203e-01 -8.2458359003067017e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>4</maxWeakCount>
      <stageThreshold>-4.6354478597640991e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 15 3.8093451410531998e-02</internalNodes>
          <leafValues>
            -6.5853661298751831e-01 7.8325122594833374e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 16 -6.3516512513160706e-02</internalNodes>
          <leafValues>
            7.5708943605422974e-01 -5.7893043756484985e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 17 1.0678176768124104e-03</internalNodes>
          <leafValues>
            3.7489178776741028e-01 -8.9468896389007568e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 18 -3.1318329274654388e-02</internalNodes>
          <leafValues>
            3.9903047680854797e-01 -8.7834423780441284e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>5</maxWeakCount>
      <stageThreshold>-6.6871535778045654e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 19 -1.3253621291369200e-03</internalNodes>
          <leafValues>
            3.9962336421012878e-01 -7.8884756565093994e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 20 7.0475831627845764e-02</internalNodes>
          <leafValues>
            -5.1597970724105835e-01 5.6110823154449463e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 21 -8.0832540988922119e-03</internalNodes>
          <leafValues>
            7.8281003236770630e-01 -3.9840501546859741e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 22 -8.9523680508136749e-03</internalNodes>
          <leafValues>
            8.0591160058975220e-01 -3.7630853056907654e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 23 1.2453142553567886e-03</internalNodes>
          <leafValues>
            -9.2684549093246460e-01 3.3373749256134033e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>4</maxWeakCount>
      <stageThreshold>-9.1965413093566895e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 24 -6.9044925272464752e-02</internalNodes>
          <leafValues>
            5.6343191862106323e-01 -5.8966487646102905e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 25 8.6898764129728079e-04</internalNodes>
          <leafValues>
            -7.7173709869384766e-01 3.4101286530494690e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 26 5.6846771622076631e-04</internalNodes>
          <leafValues>
            -9.2406094074249268e-01 2.8474229574203491e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 27 -5.1121540367603302e-02</internalNodes>
          <leafValues>
            -9.5574444532394409e-01 1.8709675967693329e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>4</maxWeakCount>
      <stageThreshold>-6.3570952415466309e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 28 2.2723488509654999e-02</internalNodes>
          <leafValues>
            -7.0608341693878174e-01 4.0717384219169617e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 29 -3.5327131627127528e-04</internalNodes>
          <leafValues>
            2.8168752789497375e-01 -8.4660220146179199e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 30 -9.6727544441819191e-03</internalNodes>
          <leafValues>
            6.5629583597183228e-01 -3.8032576441764832e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 31 2.3220473667606711e-04</internalNodes>
          <leafValues>
            -9.4424510002136230e-01 3.1604823470115662e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>7</maxWeakCount>
      <stageThreshold>-1.0672976970672607e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 32 9.3083716928958893e-03</internalNodes>
          <leafValues>
            -6.5512818098068237e-01 4.1885244846343994e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 33 -1.8910735379904509e-03</internalNodes>
          <leafValues>
            4.5766946673393250e-01 -5.2344059944152832e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 34 3.8714814931154251e-02</internalNodes>
          <leafValues>
            -4.7889098525047302e-01 3.9360326528549194e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 35 2.0869482308626175e-02</internalNodes>
          <leafValues>
            -8.7748348712921143e-01 2.2226484119892120e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 36 3.8831822574138641e-02</internalNodes>
          <leafValues>
            -2.7491924166679382e-01 8.9942741394042969e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 37 -1.7678411677479744e-02</internalNodes>
          <leafValues>
            5.9557193517684937e-01 -4.4311273097991943e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 1.3505059480667114e-01</internalNodes>
          <leafValues>
            2.3920270800590515e-01 -9.4864767789840698e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>7</maxWeakCount>
      <stageThreshold>-1.0252301692962646e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 39 -1.3162394985556602e-02</internalNodes>
          <leafValues>
            2.6162320375442505e-01 -8.8396281003952026e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 40 -1.0054701939225197e-02</internalNodes>
          <leafValues>
            6.5505808591842651e-01 -3.7194651365280151e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 41 -7.9217195510864258e-02</internalNodes>
          <leafValues>
            4.9316436052322388e-01 -6.5072095394134521e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 42 -4.0630111470818520e-03</internalNodes>
          <leafValues>
            2.9988527297973633e-01 -7.1471321582794189e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 43 1.4437846839427948e-02</internalNodes>
          <leafValues>
            -5.0921124219894409e-01 4.6178340911865234e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 44 4.0101658552885056e-02</internalNodes>
          <leafValues>
            -2.9780334234237671e-01 7.7953940629959106e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 45 -4.0848646312952042e-03</internalNodes>
          <leafValues>
            2.8824800252914429e-01 -8.5667502880096436e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>6</maxWeakCount>
      <stageThreshold>-1.4225511550903320e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 46 -8.9182879310101271e-04</internalNodes>
          <leafValues>
            3.5832676291465759e-01 -6.1937242746353149e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 47 1.0063613299280405e-03</internalNodes>
          <leafValues>
            -7.8464436531066895e-01 2.5843974947929382e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 48 2.8321666643023491e-02</internalNodes>
          <leafValues>
            -8.6792320013046265e-01 2.0568783581256866e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 49 -7.6730079017579556e-03</internalNodes>
          <leafValues>
            -8.3713674545288086e-01 1.8820685148239136e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 50 -5.6743819732218981e-04</internalNodes>
          <leafValues>
            2.7484706044197083e-01 -6.1569923162460327e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 51 9.6898479387164116e-03</internalNodes>
          <leafValues>
            1.8552963435649872e-01 -9.7808414697647095e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>8</maxWeakCount>
      <stageThreshold>-1.3855011463165283e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 52 6.1220850329846144e-04</internalNodes>
          <leafValues>
            -6.8326532840728760e-01 3.0162161588668823e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 53 -8.8933318853378296e-02</internalNodes>
          <leafValues>
            4.5480579137802124e-01 -5.0477671623229980e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 54 -5.1430799067020416e-03</internalNodes>
          <leafValues>
            2.1777939796447754e-01 -8.3322119712829590e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 55 -5.3679551929235458e-03</internalNodes>
          <leafValues>
            -8.8389128446578979e-01 1.8521322309970856e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 56 -3.2649501226842403e-03</internalNodes>
          <leafValues>
            2.1406680345535278e-01 -7.4470895528793335e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 57 1.9063400104641914e-02</internalNodes>
          <leafValues>
            -2.5359612703323364e-01 6.8891054391860962e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 58 1.6929449513554573e-02</internalNodes>
          <leafValues>
            -2.6638773083686829e-01 8.1215131282806396e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 59 -2.4002945050597191e-02</internalNodes>
          <leafValues>
            7.5567162036895752e-01 -2.2922782599925995e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>9</maxWeakCount>
      <stageThreshold>-1.1568388938903809e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 60 -4.2567243799567223e-03</internalNodes>
          <leafValues>
            2.3565867543220520e-01 -8.6877560615539551e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 61 -5.2920663729310036e-03</internalNodes>
          <leafValues>
            2.1045872569084167e-01 -6.8911778926849365e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 62 -1.0830713436007500e-02</internalNodes>
          <leafValues>
            3.7181952595710754e-01 -5.1759254932403564e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 63 1.8135508522391319e-02</internalNodes>
          <leafValues>
            -4.8878401517868042e-01 3.2911756634712219e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 64 -4.1056025773286819e-02</internalNodes>
          <leafValues>
            -8.0619937181472778e-01 2.0921748876571655e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 65 -3.0298829078674316e-03</internalNodes>
          <leafValues>
            2.9991242289543152e-01 -5.8989518880844116e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 66 -1.5415139496326447e-02</internalNodes>
          <leafValues>
            5.6307238340377808e-01 -3.1394073367118835e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 67 -6.7220337223261595e-04</internalNodes>
          <leafValues>
            -8.0470925569534302e-01 1.9565747678279877e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 68 2.2301329299807549e-03</internalNodes>
          <leafValues>
            -8.1461864709854126e-01 1.9868282973766327e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>7</maxWeakCount>
      <stageThreshold>-9.9961853027343750e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 69 5.4531311616301537e-04</internalNodes>
          <leafValues>
            -8.2589286565780640e-01 2.3840206861495972e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 70 -2.5466326624155045e-02</internalNodes>
          <leafValues>
            4.7567376494407654e-01 -4.0613770484924316e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 71 2.9821597039699554e-02</internalNodes>
          <leafValues>
            -5.8767044544219971e-01 3.5742503404617310e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 72 -3.0612950213253498e-03</internalNodes>
          <leafValues>
            3.1347212195396423e-01 -6.0791033506393433e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 73 1.0633005877025425e-04</internalNodes>
          <leafValues>
            -8.6287385225296021e-01 1.6074493527412415e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 74 -3.6021947860717773e-02</internalNodes>
          <leafValues>
            -8.9978712797164917e-01 1.4000298082828522e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 75 -5.8310473104938865e-04</internalNodes>
          <leafValues>
            2.0586241781711578e-01 -6.1876732110977173e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>10</maxWeakCount>
      <stageThreshold>-1.3176292181015015e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 76 9.7008850425481796e-03</internalNodes>
          <leafValues>
            -3.8161179423332214e-01 4.6759387850761414e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 77 -4.9112746492028236e-03</internalNodes>
          <leafValues>
            2.4327637255191803e-01 -6.3705694675445557e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 78 -2.2220239043235779e-03</internalNodes>
          <leafValues>
            2.4684098362922668e-01 -5.8948421478271484e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 79 -8.6151035502552986e-03</internalNodes>
          <leafValues>
            5.8675009012222290e-01 -2.4683448672294617e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 80 -8.2141050370410085e-04</internalNodes>
          <leafValues>
            3.0844107270240784e-01 -5.1504701375961304e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 81 -2.2056762129068375e-02</internalNodes>
          <leafValues>
            6.9200998544692993e-01 -2.2438390552997589e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 82 1.0251153726130724e-03</internalNodes>
          <leafValues>
            1.7784692347049713e-01 -9.1322785615921021e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 83 -5.3513437509536743e-02</internalNodes>
          <leafValues>
            -8.2938271760940552e-01 1.5494863688945770e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 84 -1.1102814227342606e-02</internalNodes>
          <leafValues>
            3.7420487403869629e-01 -3.1194591522216797e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 85 -8.1165328621864319e-02</internalNodes>
          <leafValues>
            3.7560617923736572e-01 -3.7667453289031982e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>11</maxWeakCount>
      <stageThreshold>-1.3229039907455444e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 86 1.5607222914695740e-02</internalNodes>
          <leafValues>
            -5.7705813646316528e-01 2.7202501893043518e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 87 -3.3059731125831604e-02</internalNodes>
          <leafValues>
            2.7732983231544495e-01 -5.1272350549697876e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 88 1.3665590435266495e-02</internalNodes>
          <leafValues>
            -4.7773507237434387e-01 3.4079226851463318e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 89 -3.2213153317570686e-03</internalNodes>
          <leafValues>
            1.8025612831115723e-01 -6.4499467611312866e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 90 1.7954081704374403e-04</internalNodes>
          <leafValues>
            -7.6619768142700195e-01 1.6182467341423035e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 91 -8.9339225087314844e-04</internalNodes>
          <leafValues>
            1.9376808404922485e-01 -5.3751355409622192e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 92 2.7348788455128670e-02</internalNodes>
          <leafValues>
            -2.1634760499000549e-01 6.9480365514755249e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 93 -1.2872759252786636e-02</internalNodes>
          <leafValues>
            -7.6913994550704956e-01 1.9677251577377319e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 94 -4.0932115167379379e-02</internalNodes>
          <leafValues>
            6.0522669553756714e-01 -2.1989408135414124e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 95 -3.4502353519201279e-03</internalNodes>
          <leafValues>
            1.3544432818889618e-01 -9.3186426162719727e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 96 2.5438416749238968e-02</internalNodes>
          <leafValues>
            -1.8721133470535278e-01 8.0716753005981445e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>12</maxWeakCount>
      <stageThreshold>-1.1831670999526978e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 97 -1.0491382330656052e-02</internalNodes>
          <leafValues>
            1.6157989203929901e-01 -8.2066869735717773e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 98 -1.5512508153915405e-01</internalNodes>
          <leafValues>
            3.6700680851936340e-01 -3.7991186976432800e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 99 1.2169273570179939e-02</internalNodes>
          <leafValues>
            -7.8136283159255981e-01 1.8645165860652924e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 100 -7.5685544870793819e-03</internalNodes>
          <leafValues>
            1.9610267877578735e-01 -5.7123696804046631e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 101 -4.6124714426696301e-03</internalNodes>
          <leafValues>
            2.4493654072284698e-01 -5.5856764316558838e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 102 2.2560901939868927e-02</internalNodes>
          <leafValues>
            -1.5017482638359070e-01 7.9977512359619141e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 103 -2.7079004794359207e-02</internalNodes>
          <leafValues>
            5.5705589056015015e-01 -1.8833228945732117e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 104 -7.9265125095844269e-02</internalNodes>
          <leafValues>
            7.4805170297622681e-01 -1.4803686738014221e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 105 6.9058325607329607e-04</internalNodes>
          <leafValues>
            -8.1122267246246338e-01 1.7047138512134552e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 106 -6.3420715741813183e-04</internalNodes>
          <leafValues>
            -8.3421212434768677e-01 9.2289105057716370e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 107 -9.1679282486438751e-03</internalNodes>
          <leafValues>
            3.2716622948646545e-01 -3.3191049098968506e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 108 -2.9360074549913406e-03</internalNodes>
          <leafValues>
            -8.0659908056259155e-01 1.2864898145198822e-01</leafValues></_></weakClassifiers></_></stages>
  <features>
    <_>
      <rects>
        <_>
          20 20 23 2 -1.</_>
        <_>
          20 21 23 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 11 22 2 -1.</_>
        <_>
          13 12 22 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 18 48 2 -1.</_>
        <_>
          17 18 16 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          25 2 12 6 -1.</_>
        <_>
          25 5 12 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          38 6 12 12 -1.</_>
        <_>
          44 6 6 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 8 36 4 -1.</_>
        <_>
          11 9 36 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 17 12 4 -1.</_>
        <_>
          7 17 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 16 30 6 -1.</_>
        <_>
          8 18 30 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 3 12 7 -1.</_>
        <_>
          8 3 6 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 4 24 2 -1.</_>
        <_>
          18 5 24 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 0 33 14 -1.</_>
        <_>
          9 7 33 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          36 17 14 3 -1.</_>
        <_>
          43 17 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 1 15 18 -1.</_>
        <_>
          19 10 15 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 15 13 6 -1.</_>
        <_>
          10 17 13 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 1 8 10 -1.</_>
        <_>
          9 6 8 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          36 2 12 20 -1.</_>
        <_>
          42 2 6 20 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 16 20 -1.</_>
        <_>
          8 0 8 20 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 21 36 1 -1.</_>
        <_>
          17 21 18 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 16 30 6 -1.</_>
        <_>
          11 18 30 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 7 35 2 -1.</_>
        <_>
          3 8 35 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          35 1 14 18 -1.</_>
        <_>
          42 1 7 18 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          23 12 12 5 -1.</_>
        <_>
          26 12 6 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 9 12 6 -1.</_>
        <_>
          20 9 4 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 9 16 8 -1.</_>
        <_>
          18 11 16 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 16 16 -1.</_>
        <_>
          8 6 8 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          25 20 8 2 -1.</_>
        <_>
          25 21 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 12 24 2 -1.</_>
        <_>
          15 13 24 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 1 19 14 -1.</_>
        <_>
          16 8 19 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 18 35 4 -1.</_>
        <_>
          5 20 35 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          23 0 2 6 -1.</_>
        <_>
          23 3 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 12 12 5 -1.</_>
        <_>
          24 12 6 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 11 34 3 -1.</_>
        <_>
          10 12 34 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 20 34 2 -1.</_>
        <_>
          6 21 34 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 21 3 -1.</_>
        <_>
          13 1 21 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          37 4 12 18 -1.</_>
        <_>
          43 4 6 18 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 4 15 14 -1.</_>
        <_>
          16 11 15 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 14 16 8 -1.</_>
        <_>
          19 14 8 4 2.</_>
        <_>
          27 18 8 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 7 16 12 -1.</_>
        <_>
          5 7 8 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 4 19 18 -1.</_>
        <_>
          14 13 19 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          27 1 12 10 -1.</_>
        <_>
          27 6 12 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 14 12 4 -1.</_>
        <_>
          19 14 4 4 3.</_></rects>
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
          11 17 34 3 -1.</_>
        <_>
          11 18 34 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          36 16 14 3 -1.</_>
        <_>
          43 16 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 12 20 6 -1.</_>
        <_>
          16 12 10 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 19 42 3 -1.</_>
        <_>
          21 20 14 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 4 21 3 -1.</_>
        <_>
          11 5 21 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          28 19 14 2 -1.</_>
        <_>
          28 20 14 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 3 18 18 -1.</_>
        <_>
          14 12 18 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 1 7 9 -1.</_>
        <_>
          19 4 7 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 8 25 2 -1.</_>
        <_>
          5 9 25 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 4 20 6 -1.</_>
        <_>
          11 6 20 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 2 12 4 -1.</_>
        <_>
          17 3 12 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 48 7 -1.</_>
        <_>
          13 1 24 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 0 18 6 -1.</_>
        <_>
          17 3 18 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          24 1 3 6 -1.</_>
        <_>
          24 4 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 8 19 4 -1.</_>
        <_>
          17 9 19 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          27 12 8 10 -1.</_>
        <_>
          27 12 4 5 2.</_>
        <_>
          31 17 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 13 12 8 -1.</_>
        <_>
          16 13 6 4 2.</_>
        <_>
          22 17 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 12 14 8 -1.</_>
        <_>
          12 12 7 4 2.</_>
        <_>
          19 16 7 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 3 15 4 -1.</_>
        <_>
          12 5 15 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 6 27 4 -1.</_>
        <_>
          17 8 27 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 16 18 6 -1.</_>
        <_>
          9 16 6 6 3.</_></rects>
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
          16 1 20 14 -1.</_>
        <_>
          16 8 20 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 17 18 3 -1.</_>
        <_>
          18 18 18 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 9 12 9 -1.</_>
        <_>
          18 9 4 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 13 15 2 -1.</_>
        <_>
          13 14 15 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 20 15 2 -1.</_>
        <_>
          13 21 15 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 11 17 3 -1.</_>
        <_>
          13 12 17 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 12 16 -1.</_>
        <_>
          0 0 6 8 2.</_>
        <_>
          6 8 6 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          38 7 12 15 -1.</_>
        <_>
          44 7 6 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 9 26 3 -1.</_>
        <_>
          19 10 26 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 12 16 3 -1.</_>
        <_>
          18 13 16 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 3 20 6 -1.</_>
        <_>
          15 6 20 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 7 15 2 -1.</_>
        <_>
          3 8 15 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          34 1 14 6 -1.</_>
        <_>
          34 1 7 3 2.</_>
        <_>
          41 4 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 17 35 3 -1.</_>
        <_>
          8 18 35 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 17 14 1 -1.</_>
        <_>
          8 17 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          26 11 12 4 -1.</_>
        <_>
          29 11 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 0 19 3 -1.</_>
        <_>
          15 1 19 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          37 2 4 15 -1.</_>
        <_>
          37 2 2 15 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          25 1 7 3 -1.</_>
        <_>
          25 2 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 2 16 20 -1.</_>
        <_>
          17 7 16 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          22 10 12 8 -1.</_>
        <_>
          25 10 6 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 10 30 9 -1.</_>
        <_>
          30 10 10 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          36 16 14 5 -1.</_>
        <_>
          43 16 7 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 7 44 6 -1.</_>
        <_>
          5 9 44 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 3 6 8 -1.</_>
        <_>
          8 3 3 8 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          29 3 10 4 -1.</_>
        <_>
          29 5 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 12 10 4 -1.</_>
        <_>
          18 13 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          37 6 7 4 -1.</_>
        <_>
          37 8 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 10 10 12 -1.</_>
        <_>
          15 10 5 6 2.</_>
        <_>
          20 16 5 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          22 4 16 4 -1.</_>
        <_>
          22 6 16 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 14 14 8 -1.</_>
        <_>
          12 14 7 4 2.</_>
        <_>
          19 18 7 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 0 7 8 -1.</_>
        <_>
          14 4 7 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 13 14 8 -1.</_>
        <_>
          10 13 7 4 2.</_>
        <_>
          17 17 7 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 16 21 6 -1.</_>
        <_>
          20 18 21 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 33 22 -1.</_>
        <_>
          11 0 11 22 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 2 17 16 -1.</_>
        <_>
          17 10 17 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 7 28 4 -1.</_>
        <_>
          28 7 14 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 6 20 4 -1.</_>
        <_>
          3 8 20 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 15 14 6 -1.</_>
        <_>
          11 15 7 3 2.</_>
        <_>
          18 18 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          38 9 12 12 -1.</_>
        <_>
          42 9 4 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 11 24 5 -1.</_>
        <_>
          24 11 8 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 19 14 2 -1.</_>
        <_>
          10 20 14 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 2 6 2 -1.</_>
        <_>
          21 3 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          32 16 12 4 -1.</_>
        <_>
          36 16 4 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 7 12 6 -1.</_>
        <_>
          20 10 12 3 2.</_></rects>
      <tilted>0</tilted></_></features></cascade>
</opencv_storage>
