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
      <stageThreshold>-1.0293645858764648e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 0 3.4919853787869215e-03</internalNodes>
          <leafValues>
            -9.2888402938842773e-01 7.8176796436309814e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1 2.4302497506141663e-02</internalNodes>
          <leafValues>
            -8.8335675001144409e-01 8.0723506212234497e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 2 1.9039038568735123e-02</internalNodes>
          <leafValues>
            -8.6971801519393921e-01 7.8287613391876221e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>2</maxWeakCount>
      <stageThreshold>6.1922609806060791e-02</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 3 -2.5174967944622040e-02</internalNodes>
          <leafValues>
            9.2089194059371948e-01 -8.1951332092285156e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 -3.3773764967918396e-02</internalNodes>
          <leafValues>
            8.8143593072891235e-01 -8.4231835603713989e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>2</maxWeakCount>
      <stageThreshold>-1.4037036895751953e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 5 -2.6635039597749710e-02</internalNodes>
          <leafValues>
            9.0236538648605347e-01 -8.9071035385131836e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 6 -8.5744578391313553e-03</internalNodes>
          <leafValues>
            7.5033998489379883e-01 -8.5420495271682739e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>3</maxWeakCount>
      <stageThreshold>-9.7862756252288818e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 7 -2.4512700736522675e-02</internalNodes>
          <leafValues>
            8.7975847721099854e-01 -7.9957050085067749e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 8 -6.5955095924437046e-03</internalNodes>
          <leafValues>
            7.3728775978088379e-01 -7.8568261861801147e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 9 -2.6296302676200867e-01</internalNodes>
          <leafValues>
            6.0662555694580078e-01 -9.0050840377807617e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>3</maxWeakCount>
      <stageThreshold>-7.1768337488174438e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 10 -8.6476914584636688e-03</internalNodes>
          <leafValues>
            8.0846327543258667e-01 -8.2520836591720581e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 11 -2.8686013072729111e-02</internalNodes>
          <leafValues>
            8.8412147760391235e-01 -6.3607162237167358e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 12 1.2778835371136665e-02</internalNodes>
          <leafValues>
            -7.2216385602951050e-01 7.4359661340713501e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>3</maxWeakCount>
      <stageThreshold>-1.0157908201217651e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 13 1.4365836977958679e-02</internalNodes>
          <leafValues>
            -7.8330892324447632e-01 8.2265502214431763e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 14 1.7705638892948627e-03</internalNodes>
          <leafValues>
            -8.1479489803314209e-01 6.5850424766540527e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 15 -5.2223494276404381e-03</internalNodes>
          <leafValues>
            6.0975724458694458e-01 -8.9098614454269409e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>3</maxWeakCount>
      <stageThreshold>-7.9984074831008911e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 16 1.7418246716260910e-02</internalNodes>
          <leafValues>
            -8.4887456893920898e-01 7.4226802587509155e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 17 -3.3148109912872314e-02</internalNodes>
          <leafValues>
            7.2702568769454956e-01 -6.5351939201354980e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 18 -3.3259797096252441e-01</internalNodes>
          <leafValues>
            7.0255321264266968e-01 -6.7406302690505981e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>4</maxWeakCount>
      <stageThreshold>-5.9971582889556885e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 19 2.8845542110502720e-03</internalNodes>
          <leafValues>
            -8.8258063793182373e-01 5.5836737155914307e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 20 -3.0347863212227821e-02</internalNodes>
          <leafValues>
            6.1258798837661743e-01 -7.4471205472946167e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 21 -2.1842956542968750e-02</internalNodes>
          <leafValues>
            5.0759309530258179e-01 -8.3252745866775513e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 22 7.9764332622289658e-03</internalNodes>
          <leafValues>
            -7.0216363668441772e-01 5.1998376846313477e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>4</maxWeakCount>
      <stageThreshold>-8.4044229984283447e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 23 -5.7601910084486008e-02</internalNodes>
          <leafValues>
            6.6577214002609253e-01 -6.9956421852111816e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 24 4.6240463852882385e-03</internalNodes>
          <leafValues>
            -8.6655241250991821e-01 5.0575333833694458e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 25 3.8836216554045677e-03</internalNodes>
          <leafValues>
            -9.5181649923324585e-01 4.0161272883415222e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 26 1.8872845917940140e-02</internalNodes>
          <leafValues>
            -9.7731673717498779e-01 3.2406160235404968e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>5</maxWeakCount>
      <stageThreshold>-1.5361551046371460e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 27 4.8022074624896049e-03</internalNodes>
          <leafValues>
            -8.0714064836502075e-01 5.6002539396286011e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 28 -1.0187374427914619e-02</internalNodes>
          <leafValues>
            5.0898903608322144e-01 -7.6925909519195557e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 29 -2.8637028299272060e-03</internalNodes>
          <leafValues>
            3.7846457958221436e-01 -7.6833266019821167e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 30 2.5007997173815966e-03</internalNodes>
          <leafValues>
            -7.5594729185104370e-01 4.4694039225578308e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 31 -3.6151350941509008e-03</internalNodes>
          <leafValues>
            2.8952327370643616e-01 -9.1661119461059570e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>5</maxWeakCount>
      <stageThreshold>-1.1224040985107422e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 32 -4.9827132374048233e-02</internalNodes>
          <leafValues>
            7.0589929819107056e-01 -5.4209947586059570e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 33 3.0424879863858223e-02</internalNodes>
          <leafValues>
            -7.4110794067382812e-01 5.5993795394897461e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 34 -3.7584109231829643e-03</internalNodes>
          <leafValues>
            4.6939462423324585e-01 -8.5262042284011841e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 35 -3.3604404889047146e-03</internalNodes>
          <leafValues>
            2.9890680313110352e-01 -8.9667892456054688e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 36 -3.3177462220191956e-01</internalNodes>
          <leafValues>
            5.8808755874633789e-01 -5.5304032564163208e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>4</maxWeakCount>
      <stageThreshold>-7.4724459648132324e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 37 2.7686910703778267e-02</internalNodes>
          <leafValues>
            -6.8212640285491943e-01 5.8312082290649414e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 1.4990827068686485e-02</internalNodes>
          <leafValues>
            -7.3234426975250244e-01 4.9557274580001831e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 39 1.1972470674663782e-03</internalNodes>
          <leafValues>
            -8.2680875062942505e-01 3.9632707834243774e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 40 -2.2279741242527962e-03</internalNodes>
          <leafValues>
            2.7089896798133850e-01 -8.6036521196365356e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>5</maxWeakCount>
      <stageThreshold>-1.0262123346328735e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 41 -3.0131028965115547e-02</internalNodes>
          <leafValues>
            6.3971787691116333e-01 -5.4659247398376465e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 42 -5.6406203657388687e-03</internalNodes>
          <leafValues>
            7.4616205692291260e-01 -4.8861238360404968e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 43 -7.1818185970187187e-03</internalNodes>
          <leafValues>
            4.7909402847290039e-01 -6.6031807661056519e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 44 -2.4119294248521328e-03</internalNodes>
          <leafValues>
            4.0293911099433899e-01 -7.5736498832702637e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 45 -4.3139951303601265e-03</internalNodes>
          <leafValues>
            2.8726348280906677e-01 -9.5144665241241455e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>5</maxWeakCount>
      <stageThreshold>-1.3351881504058838e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 46 -1.5708204358816147e-02</internalNodes>
          <leafValues>
            6.1205834150314331e-01 -6.2661272287368774e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 47 2.0259744487702847e-03</internalNodes>
          <leafValues>
            3.9645835757255554e-01 -7.8189814090728760e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 48 2.8478105086833239e-03</internalNodes>
          <leafValues>
            -8.0229562520980835e-01 3.8334432244300842e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 49 -5.4368324577808380e-02</internalNodes>
          <leafValues>
            5.2031260728836060e-01 -5.8903080224990845e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 50 1.3925851089879870e-03</internalNodes>
          <leafValues>
            2.8629270195960999e-01 -8.8123494386672974e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>6</maxWeakCount>
      <stageThreshold>-1.1752755641937256e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 8 -1.3060497120022774e-02</internalNodes>
          <leafValues>
            5.2093023061752319e-01 -6.0540539026260376e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 51 2.2983137518167496e-02</internalNodes>
          <leafValues>
            -8.2272100448608398e-01 3.6953449249267578e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 52 2.6297537609934807e-02</internalNodes>
          <leafValues>
            -9.3758589029312134e-01 2.7361959218978882e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 53 -9.1030299663543701e-03</internalNodes>
          <leafValues>
            2.9732385277748108e-01 -7.5561559200286865e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 54 -1.9016627222299576e-02</internalNodes>
          <leafValues>
            3.5911026597023010e-01 -6.5556663274765015e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 55 -4.4717718265019357e-04</internalNodes>
          <leafValues>
            3.3747404813766479e-01 -7.6974302530288696e-01</leafValues></_></weakClassifiers></_></stages>
  <features>
    <_>
      <rects>
        <_>
          14 9 4 4 -1.</_>
        <_>
          14 11 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 12 16 10 -1.</_>
        <_>
          12 12 8 5 2.</_>
        <_>
          20 17 8 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          32 18 18 4 -1.</_>
        <_>
          41 18 9 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          31 5 12 10 -1.</_>
        <_>
          31 5 6 5 2.</_>
        <_>
          37 10 6 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 5 12 17 -1.</_>
        <_>
          8 5 6 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 0 12 9 -1.</_>
        <_>
          17 3 12 3 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          31 16 6 6 -1.</_>
        <_>
          33 18 2 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          33 10 12 7 -1.</_>
        <_>
          36 10 6 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 14 8 6 -1.</_>
        <_>
          8 14 4 3 2.</_>
        <_>
          12 17 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 42 15 -1.</_>
        <_>
          20 5 14 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          29 7 4 11 -1.</_>
        <_>
          30 8 2 11 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          12 3 8 5 -1.</_>
        <_>
          14 5 4 5 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          38 9 6 12 -1.</_>
        <_>
          41 9 3 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          32 12 8 10 -1.</_>
        <_>
          32 12 4 5 2.</_>
        <_>
          36 17 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 10 14 2 -1.</_>
        <_>
          6 10 7 1 2.</_>
        <_>
          13 11 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          29 15 9 4 -1.</_>
        <_>
          29 17 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 15 12 6 -1.</_>
        <_>
          15 15 6 3 2.</_>
        <_>
          21 18 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          38 4 9 8 -1.</_>
        <_>
          36 6 9 4 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 1 48 21 -1.</_>
        <_>
          17 1 16 21 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          24 10 10 4 -1.</_>
        <_>
          24 10 5 2 2.</_>
        <_>
          29 12 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 9 16 8 -1.</_>
        <_>
          7 9 8 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 16 26 6 -1.</_>
        <_>
          9 18 26 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          31 18 16 1 -1.</_>
        <_>
          39 18 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 2 9 11 -1.</_>
        <_>
          16 5 3 11 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          9 20 27 2 -1.</_>
        <_>
          9 21 27 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 11 11 6 -1.</_>
        <_>
          12 13 11 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          23 5 14 14 -1.</_>
        <_>
          23 12 14 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          31 10 6 8 -1.</_>
        <_>
          33 10 2 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 19 24 1 -1.</_>
        <_>
          11 19 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          28 6 14 4 -1.</_>
        <_>
          28 8 14 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 10 6 6 -1.</_>
        <_>
          15 10 2 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 4 21 6 -1.</_>
        <_>
          14 4 7 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          37 2 10 8 -1.</_>
        <_>
          35 4 10 4 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          10 13 20 8 -1.</_>
        <_>
          10 13 10 4 2.</_>
        <_>
          20 17 10 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          23 20 21 1 -1.</_>
        <_>
          30 20 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 10 16 3 -1.</_>
        <_>
          21 10 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 45 19 -1.</_>
        <_>
          15 2 15 19 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 4 8 14 -1.</_>
        <_>
          9 4 4 7 2.</_>
        <_>
          13 11 4 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          38 0 12 16 -1.</_>
        <_>
          38 0 6 8 2.</_>
        <_>
          44 8 6 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          22 10 14 2 -1.</_>
        <_>
          22 11 14 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          30 17 9 4 -1.</_>
        <_>
          30 18 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          41 8 6 8 -1.</_>
        <_>
          43 10 2 8 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          10 12 6 3 -1.</_>
        <_>
          9 13 6 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 19 12 3 -1.</_>
        <_>
          13 19 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 8 13 4 -1.</_>
        <_>
          10 9 13 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 2 15 12 -1.</_>
        <_>
          21 2 5 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          26 15 8 6 -1.</_>
        <_>
          26 15 4 3 2.</_>
        <_>
          30 18 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 6 14 5 -1.</_>
        <_>
          28 6 7 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 20 17 2 -1.</_>
        <_>
          7 21 17 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 0 9 7 -1.</_>
        <_>
          17 3 3 7 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          22 2 8 7 -1.</_>
        <_>
          26 2 4 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 9 34 9 -1.</_>
        <_>
          29 9 17 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 3 15 18 -1.</_>
        <_>
          14 12 15 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 3 26 4 -1.</_>
        <_>
          14 5 26 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 14 26 3 -1.</_>
        <_>
          18 14 13 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 5 22 4 -1.</_>
        <_>
          18 5 11 2 2.</_>
        <_>
          29 7 11 2 2.</_></rects>
      <tilted>0</tilted></_></features></cascade>
</opencv_storage>
