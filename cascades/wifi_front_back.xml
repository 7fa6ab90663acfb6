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
      <stageThreshold>-1.7199599742889404e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 0 2.3471373133361340e-03</internalNodes>
          <leafValues>
            -8.2326054573059082e-01 7.9812902212142944e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1 -8.9985756203532219e-03</internalNodes>
          <leafValues>
            6.5126454830169678e-01 -9.2162090539932251e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>3</maxWeakCount>
      <stageThreshold>-9.7949153184890747e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 2 -2.7295200154185295e-02</internalNodes>
          <leafValues>
            8.3587223291397095e-01 -8.6564886569976807e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 3 1.9249293953180313e-02</internalNodes>
          <leafValues>
            -7.6389831304550171e-01 8.6925160884857178e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 -1.3521767687052488e-03</internalNodes>
          <leafValues>
            6.5005564689636230e-01 -8.5443443059921265e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>3</maxWeakCount>
      <stageThreshold>-9.5919823646545410e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 5 3.7605769932270050e-02</internalNodes>
          <leafValues>
            -7.8795677423477173e-01 7.4428778886795044e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 6 -1.1749834753572941e-02</internalNodes>
          <leafValues>
            5.3462463617324829e-01 -8.3953797817230225e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 7 2.0319011528044939e-03</internalNodes>
          <leafValues>
            -7.0586609840393066e-01 6.8658816814422607e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>3</maxWeakCount>
      <stageThreshold>-1.2048356533050537e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 8 -1.3988001272082329e-02</internalNodes>
          <leafValues>
            7.5683319568634033e-01 -8.5516506433486938e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 9 2.6554971933364868e-02</internalNodes>
          <leafValues>
            -7.8267699480056763e-01 6.1133688688278198e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 10 -9.9575132131576538e-02</internalNodes>
          <leafValues>
            4.3300643563270569e-01 -8.8802236318588257e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>5</maxWeakCount>
      <stageThreshold>-1.1464676856994629e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 11 -2.3111024871468544e-02</internalNodes>
          <leafValues>
            6.1245989799499512e-01 -7.3582828044891357e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 12 -6.1488333158195019e-03</internalNodes>
          <leafValues>
            4.7065687179565430e-01 -7.7803760766983032e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 13 -1.6796419024467468e-01</internalNodes>
          <leafValues>
            6.1516511440277100e-01 -6.4904004335403442e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 14 1.1666646227240562e-02</internalNodes>
          <leafValues>
            -7.2264188528060913e-01 4.9202373623847961e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 15 -8.6144788656383753e-04</internalNodes>
          <leafValues>
            4.9038562178611755e-01 -7.0451432466506958e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>5</maxWeakCount>
      <stageThreshold>-9.1978293657302856e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 16 -4.0831018239259720e-02</internalNodes>
          <leafValues>
            6.4834666252136230e-01 -7.8644537925720215e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 17 2.6252791285514832e-03</internalNodes>
          <leafValues>
            -6.8958973884582520e-01 5.6673717498779297e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 18 -3.9145249873399734e-02</internalNodes>
          <leafValues>
            5.8071595430374146e-01 -7.8509622812271118e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 19 -2.0738963037729263e-02</internalNodes>
          <leafValues>
            7.0938879251480103e-01 -5.8535003662109375e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 20 -2.0979801192879677e-03</internalNodes>
          <leafValues>
            6.7037153244018555e-01 -5.4283207654953003e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>3</maxWeakCount>
      <stageThreshold>-8.2827806472778320e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 21 5.9447749517858028e-03</internalNodes>
          <leafValues>
            -5.8201175928115845e-01 7.8863704204559326e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 22 -2.8292387723922729e-03</internalNodes>
          <leafValues>
            4.3274676799774170e-01 -8.9730834960937500e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 23 -1.6358019784092903e-02</internalNodes>
          <leafValues>
            6.5104204416275024e-01 -5.8882462978363037e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>5</maxWeakCount>
      <stageThreshold>-1.0472395420074463e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 24 -1.6946017742156982e-02</internalNodes>
          <leafValues>
            6.8784391880035400e-01 -6.8715643882751465e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 25 4.7574602067470551e-03</internalNodes>
          <leafValues>
            -5.9268999099731445e-01 5.5550259351730347e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 26 -3.8390990346670151e-02</internalNodes>
          <leafValues>
            6.0317057371139526e-01 -5.5994606018066406e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 27 7.7954805456101894e-03</internalNodes>
          <leafValues>
            -8.5239803791046143e-01 4.1179975867271423e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 28 -1.5983255580067635e-03</internalNodes>
          <leafValues>
            4.8183432221412659e-01 -6.4056569337844849e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>5</maxWeakCount>
      <stageThreshold>-1.0914926528930664e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 29 -1.5665462613105774e-01</internalNodes>
          <leafValues>
            4.9944284558296204e-01 -6.3791632652282715e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 30 -4.2402418330311775e-04</internalNodes>
          <leafValues>
            4.2231541872024536e-01 -7.7007317543029785e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 31 3.5095466300845146e-03</internalNodes>
          <leafValues>
            -6.2643605470657349e-01 5.0096857547760010e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 32 2.9838185757398605e-02</internalNodes>
          <leafValues>
            -5.9827089309692383e-01 4.8991918563842773e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 33 3.8745133206248283e-03</internalNodes>
          <leafValues>
            -5.9071171283721924e-01 4.1379919648170471e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>7</maxWeakCount>
      <stageThreshold>-1.5142958164215088e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 34 -2.4703890085220337e-02</internalNodes>
          <leafValues>
            5.1595997810363770e-01 -5.6970018148422241e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 35 -7.4448594823479652e-03</internalNodes>
          <leafValues>
            4.1326907277107239e-01 -7.3235535621643066e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 36 -5.5785942077636719e-01</internalNodes>
          <leafValues>
            4.6135839819908142e-01 -6.6149044036865234e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 37 2.6846970431506634e-03</internalNodes>
          <leafValues>
            -6.0072773694992065e-01 3.6450830101966858e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 -3.6897072568535805e-03</internalNodes>
          <leafValues>
            2.8377166390419006e-01 -7.2366827726364136e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 39 -1.7044001724570990e-03</internalNodes>
          <leafValues>
            3.7476748228073120e-01 -5.8717161417007446e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 40 -1.6515027731657028e-02</internalNodes>
          <leafValues>
            2.5325429439544678e-01 -8.0191814899444580e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>7</maxWeakCount>
      <stageThreshold>-1.2781898975372314e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 41 1.8916567787528038e-02</internalNodes>
          <leafValues>
            -4.5653086900711060e-01 6.7140209674835205e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 42 8.5610020905733109e-03</internalNodes>
          <leafValues>
            -4.3116104602813721e-01 5.2532976865768433e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 43 4.3813469819724560e-03</internalNodes>
          <leafValues>
            -6.5712136030197144e-01 3.8074073195457458e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 44 -1.7424898687750101e-03</internalNodes>
          <leafValues>
            4.9825650453567505e-01 -4.8328971862792969e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 45 -1.9582232460379601e-02</internalNodes>
          <leafValues>
            4.3050023913383484e-01 -6.1178070306777954e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 46 4.8882123082876205e-03</internalNodes>
          <leafValues>
            -9.0759992599487305e-01 2.3320579528808594e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 47 -4.7145382268354297e-05</internalNodes>
          <leafValues>
            -7.9166531562805176e-01 1.7199718952178955e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>7</maxWeakCount>
      <stageThreshold>-1.6092400550842285e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 48 5.5358856916427612e-02</internalNodes>
          <leafValues>
            -6.9148224592208862e-01 4.1092067956924438e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 49 -7.6608889503404498e-04</internalNodes>
          <leafValues>
            2.4472209811210632e-01 -8.6386215686798096e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 50 -3.8473322987556458e-02</internalNodes>
          <leafValues>
            3.2935211062431335e-01 -6.7398524284362793e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 51 -1.0258176922798157e-01</internalNodes>
          <leafValues>
            2.5843837857246399e-01 -8.0323797464370728e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 52 -5.4233567789196968e-04</internalNodes>
          <leafValues>
            3.1905335187911987e-01 -6.1123901605606079e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 53 6.5565258264541626e-03</internalNodes>
          <leafValues>
            -5.2950084209442139e-01 4.3104058504104614e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 54 -5.6304773315787315e-03</internalNodes>
          <leafValues>
            3.3191111683845520e-01 -6.0953050851821899e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>7</maxWeakCount>
      <stageThreshold>-1.5623582601547241e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 55 2.0623559132218361e-02</internalNodes>
          <leafValues>
            -4.8574239015579224e-01 5.0254321098327637e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 56 -5.3381966426968575e-03</internalNodes>
          <leafValues>
            3.6994346976280212e-01 -5.9187752008438110e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 57 -6.5098651684820652e-03</internalNodes>
          <leafValues>
            3.6781251430511475e-01 -5.7218945026397705e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 58 9.5074845012277365e-04</internalNodes>
          <leafValues>
            -6.1330747604370117e-01 2.7780112624168396e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 59 1.9141854863846675e-05</internalNodes>
          <leafValues>
            1.8810048699378967e-01 -9.0977102518081665e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 60 -7.8834785381332040e-04</internalNodes>
          <leafValues>
            2.8112378716468811e-01 -6.2236481904983521e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 61 -5.1702378550544381e-04</internalNodes>
          <leafValues>
            -7.9606860876083374e-01 1.9502098858356476e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>8</maxWeakCount>
      <stageThreshold>-1.3203525543212891e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 62 -4.4112903997302055e-03</internalNodes>
          <leafValues>
            4.2298743128776550e-01 -4.9108588695526123e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 63 3.4403752535581589e-02</internalNodes>
          <leafValues>
            -6.4809131622314453e-01 3.1981241703033447e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 64 -1.4555951580405235e-02</internalNodes>
          <leafValues>
            5.6166702508926392e-01 -3.7128162384033203e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 65 -1.5916995471343398e-03</internalNodes>
          <leafValues>
            2.8460958600044250e-01 -8.0071526765823364e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 66 2.0904766279272735e-04</internalNodes>
          <leafValues>
            -5.3444331884384155e-01 3.1740251183509827e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 67 3.1114388548303396e-05</internalNodes>
          <leafValues>
            1.9968624413013458e-01 -8.5601735115051270e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 68 -1.1761696077883244e-03</internalNodes>
          <leafValues>
            1.9244424998760223e-01 -7.8585702180862427e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 69 1.8654526211321354e-03</internalNodes>
          <leafValues>
            1.9983737170696259e-01 -8.0649816989898682e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>6</maxWeakCount>
      <stageThreshold>-8.4468364715576172e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 70 -6.0620959848165512e-02</internalNodes>
          <leafValues>
            3.1990477442741394e-01 -6.8806618452072144e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 71 6.6517293453216553e-03</internalNodes>
          <leafValues>
            -5.7692199945449829e-01 3.4072425961494446e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 72 9.7392126917839050e-03</internalNodes>
          <leafValues>
            -2.7723607420921326e-01 6.3394433259963989e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 73 -2.6371600106358528e-03</internalNodes>
          <leafValues>
            -8.9148765802383423e-01 2.1467709541320801e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 74 -3.4613786265254021e-03</internalNodes>
          <leafValues>
            3.8108295202255249e-01 -4.4619411230087280e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 75 6.1573737184517086e-06</internalNodes>
          <leafValues>
            1.9997434318065643e-01 -9.8621976375579834e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>10</maxWeakCount>
      <stageThreshold>-1.5369040966033936e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 76 -3.3606898796278983e-05</internalNodes>
          <leafValues>
            -6.5532881021499634e-01 2.4935288727283478e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 77 1.1724925599992275e-02</internalNodes>
          <leafValues>
            -5.7941132783889771e-01 2.9021340608596802e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 78 -5.2226958796381950e-03</internalNodes>
          <leafValues>
            2.6664873957633972e-01 -6.1538028717041016e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 79 -8.1784359645098448e-04</internalNodes>
          <leafValues>
            2.5408822298049927e-01 -7.5451064109802246e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 80 2.3454595357179642e-02</internalNodes>
          <leafValues>
            -7.1351891756057739e-01 1.9135387241840363e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 81 -6.2139243818819523e-03</internalNodes>
          <leafValues>
            -5.8403348922729492e-01 2.4018439650535583e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 82 1.8675830215215683e-03</internalNodes>
          <leafValues>
            -5.4444575309753418e-01 3.1642922759056091e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 83 -9.2680770903825760e-03</internalNodes>
          <leafValues>
            2.0957830548286438e-01 -7.8528815507888794e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 84 6.7751482129096985e-03</internalNodes>
          <leafValues>
            -4.2600807547569275e-01 3.5054183006286621e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 85 2.1603652276098728e-03</internalNodes>
          <leafValues>
            -3.6524075269699097e-01 3.9440283179283142e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>10</maxWeakCount>
      <stageThreshold>-1.4284296035766602e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 86 -3.4510783851146698e-02</internalNodes>
          <leafValues>
            -7.0282816886901855e-01 2.9568460583686829e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 87 8.3430893719196320e-03</internalNodes>
          <leafValues>
            -5.0197368860244751e-01 2.8181865811347961e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 88 -1.3810858130455017e-02</internalNodes>
          <leafValues>
            2.6067879796028137e-01 -6.8051433563232422e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 89 -7.0571582764387131e-03</internalNodes>
          <leafValues>
            3.5200288891792297e-01 -4.6946573257446289e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 90 -6.0079135000705719e-03</internalNodes>
          <leafValues>
            1.9771102070808411e-01 -7.7097111940383911e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 91 -1.7440551891922951e-03</internalNodes>
          <leafValues>
            2.5864282250404358e-01 -5.3723478317260742e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 92 2.1515076514333487e-03</internalNodes>
          <leafValues>
            1.5794312953948975e-01 -7.9714155197143555e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 93 1.8177554011344910e-04</internalNodes>
          <leafValues>
            1.3484042882919312e-01 -8.5215085744857788e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 94 -9.0619607362896204e-04</internalNodes>
          <leafValues>
            2.9166918992996216e-01 -4.8013383150100708e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 95 3.9766272529959679e-03</internalNodes>
          <leafValues>
            -4.8647961020469666e-01 3.4809952974319458e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>10</maxWeakCount>
      <stageThreshold>-1.0146032571792603e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 96 7.1086536627262831e-04</internalNodes>
          <leafValues>
            -6.2844038009643555e-01 3.0534917116165161e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 97 -3.2701115123927593e-03</internalNodes>
          <leafValues>
            2.9594141244888306e-01 -4.8495402932167053e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 98 1.8540943041443825e-02</internalNodes>
          <leafValues>
            -6.0897648334503174e-01 2.6052573323249817e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 99 -3.3840161631815135e-04</internalNodes>
          <leafValues>
            1.8591554462909698e-01 -6.7630177736282349e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 100 -3.1635356135666370e-03</internalNodes>
          <leafValues>
            4.0909749269485474e-01 -3.6370286345481873e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 101 2.6485533453524113e-05</internalNodes>
          <leafValues>
            1.5139383077621460e-01 -8.3532088994979858e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 102 -1.5670761466026306e-02</internalNodes>
          <leafValues>
            1.9772021472454071e-01 -5.9114301204681396e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 103 -1.2842357158660889e-02</internalNodes>
          <leafValues>
            -9.0229713916778564e-01 1.3461168110370636e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 104 -1.6456447541713715e-02</internalNodes>
          <leafValues>
            4.2348763346672058e-01 -3.7794104218482971e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 105 5.5785290896892548e-04</internalNodes>
          <leafValues>
            2.1278920769691467e-01 -5.7924091815948486e-01</leafValues></_></weakClassifiers></_></stages>
  <features>
    <_>
      <rects>
        <_>
          25 15 2 4 -1.</_>
        <_>
          25 17 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 3 26 4 -1.</_>
        <_>
          8 5 26 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 10 20 -1.</_>
        <_>
          5 1 5 20 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          42 2 8 17 -1.</_>
        <_>
          46 2 4 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 8 12 4 -1.</_>
        <_>
          19 10 12 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          40 7 10 13 -1.</_>
        <_>
          45 7 5 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          22 7 3 15 -1.</_>
        <_>
          22 12 3 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          42 18 4 4 -1.</_>
        <_>
          42 20 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 15 10 6 -1.</_>
        <_>
          5 15 5 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          36 4 14 12 -1.</_>
        <_>
          43 4 7 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 40 12 -1.</_>
        <_>
          5 7 40 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 8 13 -1.</_>
        <_>
          4 8 4 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          39 0 2 12 -1.</_>
        <_>
          39 6 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 3 48 14 -1.</_>
        <_>
          18 3 16 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 15 22 4 -1.</_>
        <_>
          7 15 11 2 2.</_>
        <_>
          18 17 11 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 4 1 6 -1.</_>
        <_>
          7 7 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 24 20 -1.</_>
        <_>
          7 2 12 20 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 20 25 2 -1.</_>
        <_>
          4 21 25 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          26 2 24 20 -1.</_>
        <_>
          32 2 12 20 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          26 12 16 8 -1.</_>
        <_>
          26 12 8 4 2.</_>
        <_>
          34 16 8 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 25 3 -1.</_>
        <_>
          7 1 25 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 1 8 12 -1.</_>
        <_>
          7 1 4 6 2.</_>
        <_>
          11 7 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 3 24 8 -1.</_>
        <_>
          14 5 24 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 10 4 -1.</_>
        <_>
          5 8 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          34 16 16 5 -1.</_>
        <_>
          38 16 8 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 4 12 6 -1.</_>
        <_>
          6 4 6 3 2.</_>
        <_>
          12 7 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 9 10 11 -1.</_>
        <_>
          5 9 5 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 10 18 10 -1.</_>
        <_>
          7 10 9 5 2.</_>
        <_>
          16 15 9 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 0 16 2 -1.</_>
        <_>
          14 1 16 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 48 16 -1.</_>
        <_>
          14 0 24 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          28 9 5 4 -1.</_>
        <_>
          28 11 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          28 20 18 2 -1.</_>
        <_>
          28 21 18 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          40 11 10 8 -1.</_>
        <_>
          45 11 5 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 18 9 4 -1.</_>
        <_>
          2 20 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 15 15 5 -1.</_>
        <_>
          5 15 5 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          40 3 6 12 -1.</_>
        <_>
          40 7 6 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 4 48 18 -1.</_>
        <_>
          18 10 16 6 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          42 19 8 2 -1.</_>
        <_>
          46 19 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 3 16 6 -1.</_>
        <_>
          16 5 16 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 14 11 4 -1.</_>
        <_>
          20 15 11 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 9 10 -1.</_>
        <_>
          5 6 9 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 18 40 1 -1.</_>
        <_>
          16 18 20 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 1 8 14 -1.</_>
        <_>
          8 1 4 7 2.</_>
        <_>
          12 8 4 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          34 18 14 4 -1.</_>
        <_>
          34 20 14 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          25 0 9 2 -1.</_>
        <_>
          25 1 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          34 7 16 11 -1.</_>
        <_>
          38 7 8 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          23 13 7 6 -1.</_>
        <_>
          23 16 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 4 8 4 -1.</_>
        <_>
          17 4 8 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          40 2 10 19 -1.</_>
        <_>
          45 2 5 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          22 8 8 8 -1.</_>
        <_>
          22 12 8 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 10 14 -1.</_>
        <_>
          5 5 5 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 1 30 18 -1.</_>
        <_>
          15 7 30 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 4 10 3 -1.</_>
        <_>
          21 5 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          23 18 22 4 -1.</_>
        <_>
          23 18 11 2 2.</_>
        <_>
          34 20 11 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 14 14 8 -1.</_>
        <_>
          1 16 14 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          38 0 12 10 -1.</_>
        <_>
          38 0 6 5 2.</_>
        <_>
          44 5 6 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 16 6 4 -1.</_>
        <_>
          4 16 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 4 5 9 -1.</_>
        <_>
          4 7 5 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 16 4 2 -1.</_>
        <_>
          21 17 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 10 11 4 -1.</_>
        <_>
          20 11 11 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 0 14 4 -1.</_>
        <_>
          18 1 14 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          24 6 3 4 -1.</_>
        <_>
          24 8 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 6 8 -1.</_>
        <_>
          1 3 3 4 2.</_>
        <_>
          4 7 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          40 10 10 11 -1.</_>
        <_>
          45 10 5 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          24 1 18 4 -1.</_>
        <_>
          30 1 6 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 13 40 1 -1.</_>
        <_>
          15 13 20 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 20 2 2 -1.</_>
        <_>
          12 21 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 7 30 4 -1.</_>
        <_>
          11 9 30 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 4 16 2 -1.</_>
        <_>
          18 5 16 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 13 28 2 -1.</_>
        <_>
          14 14 28 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 24 18 -1.</_>
        <_>
          6 4 12 18 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 20 42 2 -1.</_>
        <_>
          8 21 42 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 17 18 3 -1.</_>
        <_>
          14 18 18 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 12 31 4 -1.</_>
        <_>
          8 14 31 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          31 4 12 4 -1.</_>
        <_>
          31 4 6 2 2.</_>
        <_>
          37 6 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 13 27 3 -1.</_>
        <_>
          19 14 9 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          22 5 12 9 -1.</_>
        <_>
          22 8 12 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 4 7 -1.</_>
        <_>
          11 0 2 7 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          37 13 10 9 -1.</_>
        <_>
          37 16 10 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          25 13 2 6 -1.</_>
        <_>
          25 15 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          40 4 10 14 -1.</_>
        <_>
          45 4 5 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 12 18 6 -1.</_>
        <_>
          21 12 6 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 20 10 2 -1.</_>
        <_>
          7 21 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 3 23 4 -1.</_>
        <_>
          14 5 23 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 1 6 20 -1.</_>
        <_>
          9 1 3 10 2.</_>
        <_>
          12 11 3 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          43 5 6 4 -1.</_>
        <_>
          43 5 3 2 2.</_>
        <_>
          46 7 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 1 16 15 -1.</_>
        <_>
          15 6 16 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 7 4 9 -1.</_>
        <_>
          9 7 2 9 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          25 11 22 8 -1.</_>
        <_>
          25 11 11 4 2.</_>
        <_>
          36 15 11 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          26 0 15 6 -1.</_>
        <_>
          31 0 5 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 0 19 6 -1.</_>
        <_>
          15 3 19 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 16 4 6 -1.</_>
        <_>
          7 18 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 11 15 4 -1.</_>
        <_>
          19 13 15 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 5 17 6 -1.</_>
        <_>
          20 8 17 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 19 31 3 -1.</_>
        <_>
          12 20 31 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          43 18 6 3 -1.</_>
        <_>
          46 18 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 14 16 4 -1.</_>
        <_>
          3 14 8 2 2.</_>
        <_>
          11 16 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 6 8 2 -1.</_>
        <_>
          5 6 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 11 22 8 -1.</_>
        <_>
          5 11 11 4 2.</_>
        <_>
          16 15 11 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          40 5 2 4 -1.</_>
        <_>
          40 7 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 1 8 3 -1.</_>
        <_>
          15 1 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          25 13 5 4 -1.</_>
        <_>
          25 14 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          35 15 15 5 -1.</_>
        <_>
          40 15 5 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 4 9 12 -1.</_>
        <_>
          22 8 3 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          38 14 12 8 -1.</_>
        <_>
          38 16 12 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 3 9 12 -1.</_>
        <_>
          21 6 9 6 2.</_></rects>
      <tilted>0</tilted></_></features></cascade>
</opencv_storage>
