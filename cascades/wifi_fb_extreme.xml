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
  <stageNum>15</stageNum>
  <stages>
    <_>
      <maxWeakCount>3</maxWeakCount>
      <stageThreshold>-1.0592799186706543e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 0 3.6401011049747467e-02</internalNodes>
          <leafValues>
            -8.8490658998489380e-01 8.6825162172317505e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1 -3.4707486629486084e-02</internalNodes>
          <leafValues>
            8.4212136268615723e-01 -8.9533126354217529e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 2 1.2222783640027046e-02</internalNodes>
          <leafValues>
            -8.9259123802185059e-01 7.2095799446105957e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>3</maxWeakCount>
      <stageThreshold>-9.6750998497009277e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 3 -5.5430535227060318e-02</internalNodes>
          <leafValues>
            9.9232149124145508e-01 -9.4722700119018555e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 -6.1682946979999542e-02</internalNodes>
          <leafValues>
            9.0937167406082153e-01 -8.6011821031570435e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 5 2.3551225662231445e-02</internalNodes>
          <leafValues>
            -8.4111493825912476e-01 8.3983522653579712e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>3</maxWeakCount>
      <stageThreshold>-1.0068442821502686e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 6 -1.9112989306449890e-01</internalNodes>
          <leafValues>
            8.0956804752349854e-01 -9.4369244575500488e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 7 9.0180356055498123e-03</internalNodes>
          <leafValues>
            -8.4909808635711670e-01 8.8396829366683960e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 8 -3.7148460745811462e-02</internalNodes>
          <leafValues>
            7.8594619035720825e-01 -8.6256843805313110e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>2</maxWeakCount>
      <stageThreshold>-1.8331062793731689e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 9 -2.3595159873366356e-03</internalNodes>
          <leafValues>
            7.8373384475708008e-01 -9.2374730110168457e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 10 -1.8598304595798254e-03</internalNodes>
          <leafValues>
            7.4043667316436768e-01 -9.4385516643524170e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>2</maxWeakCount>
      <stageThreshold>-3.3351522684097290e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 11 5.1257357001304626e-02</internalNodes>
          <leafValues>
            -9.2861008644104004e-01 7.9823338985443115e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 12 1.6498142853379250e-02</internalNodes>
          <leafValues>
            -8.7012875080108643e-01 5.9509485960006714e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>4</maxWeakCount>
      <stageThreshold>-4.5476204156875610e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 13 -3.1935334205627441e-02</internalNodes>
          <leafValues>
            7.9171895980834961e-01 -7.8580325841903687e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 14 -2.5851223617792130e-03</internalNodes>
          <leafValues>
            6.0398989915847778e-01 -8.2578533887863159e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 15 -6.7773945629596710e-03</internalNodes>
          <leafValues>
            5.3530412912368774e-01 -8.6010086536407471e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 16 -3.2423809170722961e-03</internalNodes>
          <leafValues>
            6.2152242660522461e-01 -7.0107585191726685e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>5</maxWeakCount>
      <stageThreshold>-1.2506616115570068e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 17 -1.9500933587551117e-02</internalNodes>
          <leafValues>
            6.1745715141296387e-01 -7.9025363922119141e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 18 -4.8734642565250397e-02</internalNodes>
          <leafValues>
            4.8591589927673340e-01 -8.3518248796463013e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 19 -2.6764249801635742e-01</internalNodes>
          <leafValues>
            4.3670427799224854e-01 -7.0008391141891479e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 20 -8.0893989652395248e-03</internalNodes>
          <leafValues>
            7.1367019414901733e-01 -5.6781303882598877e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 21 -5.1247745752334595e-02</internalNodes>
          <leafValues>
            5.1901280879974365e-01 -7.7560001611709595e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>5</maxWeakCount>
      <stageThreshold>-1.2564495801925659e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 22 -6.6556468605995178e-02</internalNodes>
          <leafValues>
            6.9060188531875610e-01 -6.2108260393142700e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 23 1.4589910395443439e-02</internalNodes>
          <leafValues>
            -7.0303463935852051e-01 5.7930648326873779e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 24 -2.2630905732512474e-03</internalNodes>
          <leafValues>
            4.9543386697769165e-01 -7.1636837720870972e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 25 1.0158829391002655e-02</internalNodes>
          <leafValues>
            -7.6913678646087646e-01 4.5289045572280884e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 26 -3.7675946950912476e-02</internalNodes>
          <leafValues>
            3.3114561438560486e-01 -8.0506539344787598e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>5</maxWeakCount>
      <stageThreshold>-1.0912786722183228e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 27 6.0436679050326347e-03</internalNodes>
          <leafValues>
            -5.9315204620361328e-01 5.8490568399429321e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 28 -4.6429391950368881e-02</internalNodes>
          <leafValues>
            4.6666204929351807e-01 -8.9507651329040527e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 29 -2.5902735069394112e-02</internalNodes>
          <leafValues>
            4.4556027650833130e-01 -6.7987883090972900e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 30 -3.1452248804271221e-03</internalNodes>
          <leafValues>
            6.1916905641555786e-01 -5.8916646242141724e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 31 3.2244652509689331e-02</internalNodes>
          <leafValues>
            -6.4054065942764282e-01 4.8793748021125793e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>4</maxWeakCount>
      <stageThreshold>-6.8477916717529297e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 32 1.2365339789539576e-03</internalNodes>
          <leafValues>
            -6.0473138093948364e-01 6.2252664566040039e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 33 -1.1806646361947060e-02</internalNodes>
          <leafValues>
            -9.2666429281234741e-01 3.5750302672386169e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 34 4.5831108582206070e-04</internalNodes>
          <leafValues>
            -6.7192536592483521e-01 4.5530864596366882e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 35 -6.4165443181991577e-02</internalNodes>
          <leafValues>
            3.9130789041519165e-01 -7.5405991077423096e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>6</maxWeakCount>
      <stageThreshold>-1.0413503646850586e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 36 -1.6520939767360687e-02</internalNodes>
          <leafValues>
            4.5031625032424927e-01 -7.1216523647308350e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 37 -2.2356170415878296e-01</internalNodes>
          <leafValues>
            4.1625985503196716e-01 -8.2110667228698730e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 -4.0087085217237473e-03</internalNodes>
          <leafValues>
            3.1206461787223816e-01 -8.8035708665847778e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 39 9.9602770060300827e-03</internalNodes>
          <leafValues>
            -9.2800992727279663e-01 2.2469915449619293e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 40 -6.1670378781855106e-03</internalNodes>
          <leafValues>
            4.9398270249366760e-01 -5.3594499826431274e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 41 9.3531161546707153e-03</internalNodes>
          <leafValues>
            -5.4481709003448486e-01 5.2104300260543823e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>5</maxWeakCount>
      <stageThreshold>-1.1710445880889893e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 42 -2.0930650830268860e-01</internalNodes>
          <leafValues>
            4.2124813795089722e-01 -8.6697250604629517e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 43 4.1098557412624359e-02</internalNodes>
          <leafValues>
            -6.7164427042007446e-01 4.6739199757575989e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 44 7.4237147346138954e-03</internalNodes>
          <leafValues>
            -6.7993330955505371e-01 4.1716569662094116e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 45 -2.1025557070970535e-03</internalNodes>
          <leafValues>
            5.1578640937805176e-01 -4.9481952190399170e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 46 -1.7549243057146668e-03</internalNodes>
          <leafValues>
            5.3171902894973755e-01 -4.8970478773117065e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>4</maxWeakCount>
      <stageThreshold>-7.1565687656402588e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 47 -4.3248437345027924e-02</internalNodes>
          <leafValues>
            4.5462346076965332e-01 -6.3462114334106445e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 48 -7.0763438940048218e-02</internalNodes>
          <leafValues>
            4.1592016816139221e-01 -7.8345680236816406e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 49 7.9781748354434967e-03</internalNodes>
          <leafValues>
            -9.4828957319259644e-01 2.6962682604789734e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 50 4.7895768657326698e-03</internalNodes>
          <leafValues>
            -5.6838470697402954e-01 4.3279424309730530e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>4</maxWeakCount>
      <stageThreshold>-7.9637616872787476e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 51 7.4989847838878632e-02</internalNodes>
          <leafValues>
            -6.9808876514434814e-01 4.3863219022750854e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 52 2.1907167683821172e-04</internalNodes>
          <leafValues>
            -5.8191359043121338e-01 5.6330460309982300e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 53 3.5099114029435441e-05</internalNodes>
          <leafValues>
            2.7017921209335327e-01 -9.3411326408386230e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 54 -5.9607001021504402e-03</internalNodes>
          <leafValues>
            2.1344698965549469e-01 -9.2073494195938110e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>5</maxWeakCount>
      <stageThreshold>-1.2571561336517334e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 55 -7.8418124467134476e-03</internalNodes>
          <leafValues>
            5.0217145681381226e-01 -6.0606896877288818e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 56 -3.2687389757484198e-03</internalNodes>
          <leafValues>
            -8.7241321802139282e-01 3.0979269742965698e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 57 -6.1912578530609608e-04</internalNodes>
          <leafValues>
            3.7938287854194641e-01 -6.0676270723342896e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 58 -4.0690880268812180e-03</internalNodes>
          <leafValues>
            3.8006404042243958e-01 -6.2186533212661743e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 59 9.2452328317449428e-06</internalNodes>
          <leafValues>
            2.6774814724922180e-01 -9.2811131477355957e-01</leafValues></_></weakClassifiers></_></stages>
  <features>
    <_>
      <rects>
        <_>
          40 6 10 11 -1.</_>
        <_>
          45 6 5 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 10 13 -1.</_>
        <_>
          5 8 5 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 13 10 6 -1.</_>
        <_>
          18 16 10 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 12 20 -1.</_>
        <_>
          6 2 6 20 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 21 16 -1.</_>
        <_>
          7 6 7 16 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 6 13 -1.</_>
        <_>
          13 0 3 13 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 1 32 20 -1.</_>
        <_>
          7 6 32 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          41 2 8 12 -1.</_>
        <_>
          41 2 4 6 2.</_>
        <_>
          45 8 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          23 11 26 10 -1.</_>
        <_>
          23 11 13 5 2.</_>
        <_>
          36 16 13 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          32 19 10 1 -1.</_>
        <_>
          37 19 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 18 6 3 -1.</_>
        <_>
          6 18 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          38 9 12 12 -1.</_>
        <_>
          44 9 6 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 11 12 10 -1.</_>
        <_>
          9 11 6 5 2.</_>
        <_>
          15 16 6 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 12 14 -1.</_>
        <_>
          0 0 6 7 2.</_>
        <_>
          6 7 6 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 4 27 2 -1.</_>
        <_>
          13 5 27 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          32 8 2 12 -1.</_>
        <_>
          32 12 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          25 1 12 5 -1.</_>
        <_>
          29 1 4 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          30 17 20 2 -1.</_>
        <_>
          35 17 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 12 48 3 -1.</_>
        <_>
          16 12 16 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 2 35 20 -1.</_>
        <_>
          8 7 35 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 16 5 -1.</_>
        <_>
          15 0 8 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          34 10 15 11 -1.</_>
        <_>
          39 10 5 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 10 9 -1.</_>
        <_>
          5 8 5 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 15 24 4 -1.</_>
        <_>
          1 15 12 2 2.</_>
        <_>
          13 17 12 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 5 26 4 -1.</_>
        <_>
          19 5 13 2 2.</_>
        <_>
          32 7 13 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 8 18 13 -1.</_>
        <_>
          14 8 6 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 2 28 15 -1.</_>
        <_>
          28 2 14 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          38 2 10 2 -1.</_>
        <_>
          38 2 10 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          19 11 28 10 -1.</_>
        <_>
          19 11 14 5 2.</_>
        <_>
          33 16 14 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 12 12 7 -1.</_>
        <_>
          6 12 6 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 19 46 3 -1.</_>
        <_>
          1 20 46 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 6 8 -1.</_>
        <_>
          10 0 3 8 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          19 1 8 2 -1.</_>
        <_>
          23 1 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          22 4 11 12 -1.</_>
        <_>
          22 8 11 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          41 20 4 2 -1.</_>
        <_>
          41 21 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 10 16 -1.</_>
        <_>
          5 2 5 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          33 1 10 18 -1.</_>
        <_>
          33 1 5 9 2.</_>
        <_>
          38 10 5 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 10 48 9 -1.</_>
        <_>
          17 13 16 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 3 14 4 -1.</_>
        <_>
          21 5 14 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 15 24 6 -1.</_>
        <_>
          27 15 8 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 18 20 4 -1.</_>
        <_>
          4 18 10 2 2.</_>
        <_>
          14 20 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 4 14 6 -1.</_>
        <_>
          6 4 7 3 2.</_>
        <_>
          13 7 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 1 25 21 -1.</_>
        <_>
          19 8 25 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          42 1 6 20 -1.</_>
        <_>
          45 1 3 20 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 15 14 4 -1.</_>
        <_>
          6 15 7 2 2.</_>
        <_>
          13 17 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 32 3 -1.</_>
        <_>
          8 1 32 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          24 1 6 4 -1.</_>
        <_>
          27 1 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 16 16 5 -1.</_>
        <_>
          5 16 8 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 11 48 4 -1.</_>
        <_>
          18 11 16 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 13 33 8 -1.</_>
        <_>
          20 13 11 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 2 12 3 -1.</_>
        <_>
          23 2 4 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          30 3 20 14 -1.</_>
        <_>
          40 3 10 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 20 1 2 -1.</_>
        <_>
          10 21 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 13 24 1 -1.</_>
        <_>
          17 13 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          40 1 2 18 -1.</_>
        <_>
          40 10 2 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          33 8 16 2 -1.</_>
        <_>
          37 8 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 12 15 3 -1.</_>
        <_>
          21 13 5 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 19 2 1 -1.</_>
        <_>
          12 19 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 4 8 6 -1.</_>
        <_>
          1 4 4 3 2.</_>
        <_>
          5 7 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 14 18 1 -1.</_>
        <_>
          26 14 6 1 3.</_></rects>
      <tilted>0</tilted></_></features></cascade>
</opencv_storage>
