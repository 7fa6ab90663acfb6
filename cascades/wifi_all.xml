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
  <stageNum>20</stageNum>
  <stages>
    <_>
      <maxWeakCount>2</maxWeakCount>
      <stageThreshold>-2.2510868310928345e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 0 -1.9610762596130371e-02</internalNodes>
          <leafValues>
            6.5431571006774902e-01 -9.1714197397232056e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1 6.2369713559746742e-03</internalNodes>
          <leafValues>
            -8.3244991302490234e-01 6.9203329086303711e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>3</maxWeakCount>
      <stageThreshold>-8.2072156667709351e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 2 1.8863689154386520e-02</internalNodes>
          <leafValues>
            -7.2013807296752930e-01 8.5608756542205811e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 3 -3.4501224756240845e-02</internalNodes>
          <leafValues>
            8.0240929126739502e-01 -6.1817073822021484e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 -5.2550719119608402e-03</internalNodes>
          <leafValues>
            5.1758724451065063e-01 -8.0082988739013672e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>2</maxWeakCount>
      <stageThreshold>-8.2963347434997559e-02</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 5 -6.0673924162983894e-03</internalNodes>
          <leafValues>
            6.5388780832290649e-01 -8.9240318536758423e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 6 -4.3835327029228210e-02</internalNodes>
          <leafValues>
            8.0943983793258667e-01 -7.0609825849533081e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>5</maxWeakCount>
      <stageThreshold>-7.8488034009933472e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 7 4.2775673791766167e-03</internalNodes>
          <leafValues>
            -8.2904887199401855e-01 5.2782326936721802e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 8 3.6595489829778671e-02</internalNodes>
          <leafValues>
            -6.5109163522720337e-01 6.3656491041183472e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 9 2.7028050273656845e-02</internalNodes>
          <leafValues>
            -6.7297059297561646e-01 4.2447498440742493e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 10 2.2344438359141350e-02</internalNodes>
          <leafValues>
            -3.6517840623855591e-01 7.6614308357238770e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 11 -4.8515787348151207e-03</internalNodes>
          <leafValues>
            6.6213500499725342e-01 -4.9535790085792542e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>5</maxWeakCount>
      <stageThreshold>-1.3911308050155640e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 12 4.6989262104034424e-02</internalNodes>
          <leafValues>
            -6.8838691711425781e-01 5.2276223897933960e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 13 -8.1901019439101219e-04</internalNodes>
          <leafValues>
            5.0501525402069092e-01 -6.4273571968078613e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 14 -3.7353545427322388e-02</internalNodes>
          <leafValues>
            4.3462070822715759e-01 -6.6512042284011841e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 15 -8.8649198412895203e-02</internalNodes>
          <leafValues>
            3.6498615145683289e-01 -9.1086256504058838e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 16 -2.7936170808970928e-03</internalNodes>
          <leafValues>
            2.4012611806392670e-01 -8.2223647832870483e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>6</maxWeakCount>
      <stageThreshold>-9.2777365446090698e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 17 -3.9809472858905792e-02</internalNodes>
          <leafValues>
            6.4733177423477173e-01 -4.9033391475677490e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 18 8.0589926801621914e-04</internalNodes>
          <leafValues>
            -7.8164082765579224e-01 4.2343145608901978e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 19 -1.2365350127220154e-01</internalNodes>
          <leafValues>
            2.9037600755691528e-01 -7.5055104494094849e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 20 5.1099993288516998e-02</internalNodes>
          <leafValues>
            -4.4747883081436157e-01 5.2064245939254761e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 21 2.8098537586629391e-03</internalNodes>
          <leafValues>
            2.2605562210083008e-01 -9.0716379880905151e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 22 -1.3126159086823463e-02</internalNodes>
          <leafValues>
            2.7524828910827637e-01 -5.4802954196929932e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>5</maxWeakCount>
      <stageThreshold>-1.0843269824981689e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 23 -2.9590625781565905e-03</internalNodes>
          <leafValues>
            5.7070475816726685e-01 -6.7741936445236206e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 24 -7.0940225850790739e-04</internalNodes>
          <leafValues>
            4.6534627676010132e-01 -6.4557266235351562e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 25 -3.5372043494135141e-03</internalNodes>
          <leafValues>
            4.9607294797897339e-01 -5.3544926643371582e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 26 -2.8452358674257994e-03</internalNodes>
          <leafValues>
            4.4666668772697449e-01 -6.3043856620788574e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 27 -4.6326624578796327e-04</internalNodes>
          <leafValues>
            3.7303063273429871e-01 -6.7686098814010620e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>8</maxWeakCount>
      <stageThreshold>-1.2468628883361816e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 28 -4.0175199508666992e-02</internalNodes>
          <leafValues>
            -8.0527383089065552e-01 3.5862693190574646e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 29 1.4807793311774731e-02</internalNodes>
          <leafValues>
            -6.2967234849929810e-01 3.4561663866043091e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 30 -1.2757901567965746e-03</internalNodes>
          <leafValues>
            2.9016530513763428e-01 -7.5488716363906860e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 31 -2.4521389976143837e-02</internalNodes>
          <leafValues>
            2.9417505860328674e-01 -6.7625200748443604e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 32 2.6759181637316942e-03</internalNodes>
          <leafValues>
            -7.8874707221984863e-01 2.6679843664169312e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 33 7.9030939377844334e-04</internalNodes>
          <leafValues>
            -7.2172504663467407e-01 2.9788026213645935e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 34 -2.3846013471484184e-02</internalNodes>
          <leafValues>
            4.2102396488189697e-01 -4.6483525633811951e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 35 -2.6635751128196716e-02</internalNodes>
          <leafValues>
            5.7434278726577759e-01 -3.2017385959625244e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>7</maxWeakCount>
      <stageThreshold>-1.1145250797271729e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 36 -5.8194738812744617e-04</internalNodes>
          <leafValues>
            4.5535516738891602e-01 -5.8278709650039673e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 37 -2.0850843284279108e-03</internalNodes>
          <leafValues>
            5.0780761241912842e-01 -5.2271962165832520e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 -1.5444630756974220e-02</internalNodes>
          <leafValues>
            5.8298867940902710e-01 -4.0543577075004578e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 39 6.2099788337945938e-03</internalNodes>
          <leafValues>
            -6.6877156496047974e-01 3.1632730364799500e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 40 -3.5990118980407715e-02</internalNodes>
          <leafValues>
            5.2399963140487671e-01 -4.6057620644569397e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 41 7.0975720882415771e-04</internalNodes>
          <leafValues>
            2.9191768169403076e-01 -6.7829990386962891e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 42 1.1782554211094975e-03</internalNodes>
          <leafValues>
            -7.2341167926788330e-01 2.4874868988990784e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>9</maxWeakCount>
      <stageThreshold>-1.8143675327301025e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 43 -9.1269769473001361e-04</internalNodes>
          <leafValues>
            5.2481925487518311e-01 -5.6571429967880249e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 44 6.9328281097114086e-04</internalNodes>
          <leafValues>
            -6.2045186758041382e-01 3.4226399660110474e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 45 1.0143093764781952e-02</internalNodes>
          <leafValues>
            -5.5021333694458008e-01 3.6641377210617065e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 46 -2.5339268147945404e-02</internalNodes>
          <leafValues>
            5.1991003751754761e-01 -3.8503614068031311e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 47 -1.9998520612716675e-02</internalNodes>
          <leafValues>
            3.7009525299072266e-01 -5.8725821971893311e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 48 -9.1327745467424393e-03</internalNodes>
          <leafValues>
            4.5009714365005493e-01 -4.7647187113761902e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 49 4.5619301090482622e-05</internalNodes>
          <leafValues>
            1.9116304814815521e-01 -8.7135881185531616e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 50 1.4390992000699043e-02</internalNodes>
          <leafValues>
            -3.5077542066574097e-01 5.3283637762069702e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 51 -3.4941625781357288e-03</internalNodes>
          <leafValues>
            5.7878673076629639e-01 -3.5889434814453125e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>8</maxWeakCount>
      <stageThreshold>-1.1355552673339844e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 52 -6.6090106964111328e-02</internalNodes>
          <leafValues>
            3.5356089472770691e-01 -5.1567304134368896e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 53 -5.3953170776367188e-02</internalNodes>
          <leafValues>
            3.5764250159263611e-01 -4.6132957935333252e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 54 2.1331189200282097e-02</internalNodes>
          <leafValues>
            -5.4775577783584595e-01 3.1132969260215759e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 55 -6.1954796547070146e-04</internalNodes>
          <leafValues>
            -8.4384870529174805e-01 1.8527139723300934e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 56 -6.8221623077988625e-03</internalNodes>
          <leafValues>
            4.0239661931991577e-01 -4.1644671559333801e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 57 -1.9570556469261646e-03</internalNodes>
          <leafValues>
            2.1190255880355835e-01 -8.1231009960174561e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 58 3.5918525099987164e-05</internalNodes>
          <leafValues>
            1.8943881988525391e-01 -8.5681051015853882e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 59 4.2542233131825924e-03</internalNodes>
          <leafValues>
            -3.7411430478096008e-01 3.7401574850082397e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>7</maxWeakCount>
      <stageThreshold>-1.3893997669219971e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 60 9.9644158035516739e-03</internalNodes>
          <leafValues>
            2.8309437632560730e-01 -8.4815186262130737e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 61 4.4875182211399078e-02</internalNodes>
          <leafValues>
            -5.8678203821182251e-01 3.0348402261734009e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 62 -1.3033346273005009e-02</internalNodes>
          <leafValues>
            2.1806563436985016e-01 -7.4924296140670776e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 63 -7.6748180435970426e-04</internalNodes>
          <leafValues>
            2.8616607189178467e-01 -4.9346131086349487e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 64 -1.6274659428745508e-03</internalNodes>
          <leafValues>
            1.8492266535758972e-01 -8.3305674791336060e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 65 -5.3141294047236443e-03</internalNodes>
          <leafValues>
            3.9397779107093811e-01 -5.1411497592926025e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 66 -9.9313817918300629e-03</internalNodes>
          <leafValues>
            4.8618450760841370e-01 -3.7894240021705627e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>9</maxWeakCount>
      <stageThreshold>-1.3759434223175049e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 67 1.1035133153200150e-02</internalNodes>
          <leafValues>
            2.8757226467132568e-01 -6.4610391855239868e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 68 -1.0326725896447897e-03</internalNodes>
          <leafValues>
            3.2541766762733459e-01 -4.9158892035484314e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 69 1.1999439448118210e-02</internalNodes>
          <leafValues>
            -3.1099444627761841e-01 6.2370741367340088e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 70 7.5846479739993811e-04</internalNodes>
          <leafValues>
            1.9911475479602814e-01 -8.5349082946777344e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 71 2.9021687805652618e-03</internalNodes>
          <leafValues>
            -5.8693867921829224e-01 2.4982133507728577e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 72 1.9825545314233750e-04</internalNodes>
          <leafValues>
            1.6799709200859070e-01 -7.9153841733932495e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 73 6.6376698669046164e-04</internalNodes>
          <leafValues>
            -4.9459752440452576e-01 2.8783398866653442e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 74 2.8818992432206869e-03</internalNodes>
          <leafValues>
            -5.6289809942245483e-01 2.3180156946182251e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 75 4.9737440422177315e-03</internalNodes>
          <leafValues>
            -3.6382353305816650e-01 4.1639009118080139e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>4</maxWeakCount>
      <stageThreshold>-7.4956107139587402e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 76 -9.9013885483145714e-04</internalNodes>
          <leafValues>
            -9.4594591856002808e-01 3.3063426613807678e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 77 -9.3950003385543823e-02</internalNodes>
          <leafValues>
            3.9826476573944092e-01 -6.6716879606246948e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 78 -2.3933784104883671e-03</internalNodes>
          <leafValues>
            -9.2112082242965698e-01 2.3805698752403259e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 79 4.2050510644912720e-02</internalNodes>
          <leafValues>
            -4.3993690609931946e-01 5.2889978885650635e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>11</maxWeakCount>
      <stageThreshold>-1.5131959915161133e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 80 -9.4214204000309110e-04</internalNodes>
          <leafValues>
            3.2168388366699219e-01 -5.4655867815017700e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 81 -4.4651799835264683e-03</internalNodes>
          <leafValues>
            3.9873221516609192e-01 -3.6268606781959534e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 82 -1.9634537398815155e-02</internalNodes>
          <leafValues>
            5.9721088409423828e-01 -2.4028688669204712e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 83 -1.6210975591093302e-03</internalNodes>
          <leafValues>
            2.7833250164985657e-01 -6.0674691200256348e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 84 3.1660648528486490e-03</internalNodes>
          <leafValues>
            -3.2395896315574646e-01 4.8950117826461792e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 85 -7.7111154794692993e-02</internalNodes>
          <leafValues>
            3.3244058489799500e-01 -4.2780059576034546e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 86 -3.8338633021339774e-04</internalNodes>
          <leafValues>
            3.6210954189300537e-01 -4.1567519307136536e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 87 1.5579569153487682e-03</internalNodes>
          <leafValues>
            -3.8851690292358398e-01 3.7836974859237671e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 88 -4.9991544336080551e-02</internalNodes>
          <leafValues>
            3.0119866132736206e-01 -4.5091414451599121e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 89 8.5395172936841846e-04</internalNodes>
          <leafValues>
            2.0422530174255371e-01 -5.8162474632263184e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 90 -1.1485039722174406e-03</internalNodes>
          <leafValues>
            3.6828279495239258e-01 -3.6912906169891357e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>8</maxWeakCount>
      <stageThreshold>-1.2365297079086304e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 91 8.9953682618215680e-04</internalNodes>
          <leafValues>
            -7.4458378553390503e-01 2.0909382402896881e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 92 6.1915046535432339e-04</internalNodes>
          <leafValues>
            2.0293776690959930e-01 -8.8495892286300659e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 93 -2.7114018797874451e-02</internalNodes>
          <leafValues>
            2.2194474935531616e-01 -5.9107708930969238e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 94 -7.1985519025474787e-04</internalNodes>
          <leafValues>
            -6.6036313772201538e-01 2.0965859293937683e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 95 -4.4780254364013672e-02</internalNodes>
          <leafValues>
            4.5398241281509399e-01 -3.0769115686416626e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 96 -1.2476249597966671e-02</internalNodes>
          <leafValues>
            2.6373583078384399e-01 -6.8244886398315430e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 97 -1.3349123299121857e-02</internalNodes>
          <leafValues>
            3.3283391594886780e-01 -4.3221321702003479e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 98 -3.5466426052153111e-03</internalNodes>
          <leafValues>
            1.5521042048931122e-01 -8.8318634033203125e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>8</maxWeakCount>
      <stageThreshold>-9.3594133853912354e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 99 -4.4549003359861672e-04</internalNodes>
          <leafValues>
            -8.1682640314102173e-01 2.5057169795036316e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 100 3.1928243115544319e-03</internalNodes>
          <leafValues>
            -6.6439509391784668e-01 1.8476924300193787e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 101 -3.3980056643486023e-02</internalNodes>
          <leafValues>
            5.5397307872772217e-01 -2.5854885578155518e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 102 4.3548271059989929e-04</internalNodes>
          <leafValues>
            2.0339728891849518e-01 -7.9559928178787231e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 103 -1.3356180861592293e-03</internalNodes>
          <leafValues>
            1.5657296776771545e-01 -7.3890680074691772e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 104 -1.1614371091127396e-02</internalNodes>
          <leafValues>
            2.8286388516426086e-01 -4.9664825201034546e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 105 -1.4927574666216969e-03</internalNodes>
          <leafValues>
            -8.1902003288269043e-01 1.3155378401279449e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 106 3.7843562313355505e-04</internalNodes>
          <leafValues>
            -7.1212297677993774e-01 1.3085053861141205e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>10</maxWeakCount>
      <stageThreshold>-1.1720372438430786e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 107 -1.1191719677299261e-03</internalNodes>
          <leafValues>
            -8.1807005405426025e-01 2.0884983241558075e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 108 -2.2232015617191792e-03</internalNodes>
          <leafValues>
            3.6180070042610168e-01 -3.6832848191261292e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 109 3.3760000951588154e-04</internalNodes>
          <leafValues>
            -4.7551086544990540e-01 2.8326088190078735e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 110 7.2291027754545212e-03</internalNodes>
          <leafValues>
            -3.5132160782814026e-01 4.3341276049613953e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 111 2.0135589875280857e-03</internalNodes>
          <leafValues>
            1.8315564095973969e-01 -8.5312128067016602e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 112 -6.1556633561849594e-02</internalNodes>
          <leafValues>
            -7.8693461418151855e-01 1.3168257474899292e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 113 -9.2880241572856903e-04</internalNodes>
          <leafValues>
            3.7588280439376831e-01 -3.2700413465499878e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 114 -9.0785941574722528e-04</internalNodes>
          <leafValues>
            -8.4987217187881470e-01 1.7451603710651398e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 115 -1.3161449693143368e-02</internalNodes>
          <leafValues>
            5.5427604913711548e-01 -2.6537996530532837e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 116 -3.9755571633577347e-03</internalNodes>
          <leafValues>
            1.9480893015861511e-01 -7.0561838150024414e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>11</maxWeakCount>
      <stageThreshold>-1.0110280513763428e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 117 -4.4310733210295439e-04</internalNodes>
          <leafValues>
            2.8665044903755188e-01 -5.7578039169311523e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 118 -1.9955944269895554e-02</internalNodes>
          <leafValues>
            4.9337053298950195e-01 -2.8935909271240234e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 119 -1.2168916873633862e-03</internalNodes>
          <leafValues>
            3.9098283648490906e-01 -3.2878229022026062e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 120 -1.0971914744004607e-03</internalNodes>
          <leafValues>
            3.0204176902770996e-01 -4.7329297661781311e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 121 1.5526372939348221e-02</internalNodes>
          <leafValues>
            -5.1298683881759644e-01 2.4477477371692657e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 122 3.6639333120547235e-04</internalNodes>
          <leafValues>
            1.4789545536041260e-01 -7.6072448492050171e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 123 -7.6937697827816010e-02</internalNodes>
          <leafValues>
            3.9416933059692383e-01 -2.9483464360237122e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 124 -6.5024928189814091e-03</internalNodes>
          <leafValues>
            5.1300096511840820e-01 -2.6468700170516968e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 125 -2.4115182459354401e-03</internalNodes>
          <leafValues>
            3.3323556184768677e-01 -3.5726025700569153e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 126 -1.8836261006072164e-03</internalNodes>
          <leafValues>
            2.6973372697830200e-01 -4.4471308588981628e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 127 -1.4359771739691496e-03</internalNodes>
          <leafValues>
            2.8350815176963806e-01 -3.9374038577079773e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>12</maxWeakCount>
      <stageThreshold>-1.1280572414398193e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 128 3.6680197808891535e-04</internalNodes>
          <leafValues>
            -6.6877514123916626e-01 1.8575307726860046e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 129 -2.6459194719791412e-02</internalNodes>
          <leafValues>
            2.2389774024486542e-01 -4.9178862571716309e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 130 -1.4530332759022713e-02</internalNodes>
          <leafValues>
            2.7412837743759155e-01 -3.8122549653053284e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 131 3.7010188680142164e-03</internalNodes>
          <leafValues>
            1.0601130127906799e-01 -9.0772092342376709e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 132 -2.3146808147430420e-02</internalNodes>
          <leafValues>
            -6.4294850826263428e-01 1.3303026556968689e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 133 -3.3658006577752531e-04</internalNodes>
          <leafValues>
            3.4754809737205505e-01 -3.6625114083290100e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 134 -2.9724789783358574e-03</internalNodes>
          <leafValues>
            3.6949604749679565e-01 -3.9561310410499573e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 135 -2.6857561897486448e-03</internalNodes>
          <leafValues>
            3.0619812011718750e-01 -4.6040892601013184e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 136 -7.8082905383780599e-04</internalNodes>
          <leafValues>
            -8.9459532499313354e-01 1.1630562692880630e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 137 9.0966641437262297e-04</internalNodes>
          <leafValues>
            -6.3592869043350220e-01 1.2894487380981445e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 138 1.1643248610198498e-02</internalNodes>
          <leafValues>
            -3.4707340598106384e-01 2.9504588246345520e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 139 2.8724139556288719e-03</internalNodes>
          <leafValues>
            1.4286804199218750e-01 -8.6708998680114746e-01</leafValues></_></weakClassifiers></_></stages>
  <features>
    <_>
      <rects>
        <_>
          11 2 28 6 -1.</_>
        <_>
          11 5 28 3 2.</_></rects>
      <tilted>0</tilted></_>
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
          40 8 10 12 -1.</_>
        <_>
          45 8 5 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 14 16 -1.</_>
        <_>
          7 0 7 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 6 42 4 -1.</_>
        <_>
          2 8 42 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          23 3 17 4 -1.</_>
        <_>
          23 5 17 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 21 11 -1.</_>
        <_>
          7 10 7 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 20 35 2 -1.</_>
        <_>
          7 21 35 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          40 4 10 18 -1.</_>
        <_>
          45 4 5 18 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          26 1 24 13 -1.</_>
        <_>
          38 1 12 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 14 22 6 -1.</_>
        <_>
          8 14 11 3 2.</_>
        <_>
          19 17 11 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 17 28 3 -1.</_>
        <_>
          12 18 28 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          36 4 14 16 -1.</_>
        <_>
          43 4 7 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 0 18 3 -1.</_>
        <_>
          16 1 18 1 3.</_></rects>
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
          6 1 38 18 -1.</_>
        <_>
          6 7 38 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 15 6 -1.</_>
        <_>
          13 3 15 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 11 12 8 -1.</_>
        <_>
          6 11 6 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          37 18 6 4 -1.</_>
        <_>
          37 20 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 35 18 -1.</_>
        <_>
          8 6 35 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 1 30 7 -1.</_>
        <_>
          35 1 15 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 13 21 2 -1.</_>
        <_>
          14 14 21 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          32 13 18 8 -1.</_>
        <_>
          38 13 6 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 14 1 -1.</_>
        <_>
          7 10 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 6 12 2 -1.</_>
        <_>
          4 7 12 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 1 22 3 -1.</_>
        <_>
          18 1 11 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 14 6 8 -1.</_>
        <_>
          9 16 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          22 4 15 3 -1.</_>
        <_>
          22 5 15 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 2 14 8 -1.</_>
        <_>
          20 6 14 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          38 16 12 5 -1.</_>
        <_>
          44 16 6 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          32 6 13 4 -1.</_>
        <_>
          32 8 13 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 12 18 -1.</_>
        <_>
          6 1 6 18 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 20 37 2 -1.</_>
        <_>
          1 21 37 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          22 2 9 4 -1.</_>
        <_>
          22 3 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 7 12 12 -1.</_>
        <_>
          20 11 4 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 16 7 -1.</_>
        <_>
          13 0 8 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 4 7 3 -1.</_>
        <_>
          12 5 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 0 20 3 -1.</_>
        <_>
          18 1 20 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 10 10 -1.</_>
        <_>
          0 1 5 5 2.</_>
        <_>
          5 6 5 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 6 15 14 -1.</_>
        <_>
          18 13 15 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 16 40 6 -1.</_>
        <_>
          5 18 40 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          25 5 10 2 -1.</_>
        <_>
          30 5 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          36 19 14 3 -1.</_>
        <_>
          43 19 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 0 9 3 -1.</_>
        <_>
          17 1 9 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 2 8 4 -1.</_>
        <_>
          16 3 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 20 42 2 -1.</_>
        <_>
          5 21 42 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 9 8 11 -1.</_>
        <_>
          4 9 4 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 5 48 8 -1.</_>
        <_>
          2 7 48 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          24 6 9 5 -1.</_>
        <_>
          27 9 3 5 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          18 0 8 6 -1.</_>
        <_>
          18 3 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          39 2 10 10 -1.</_>
        <_>
          39 2 5 5 2.</_>
        <_>
          44 7 5 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 9 23 3 -1.</_>
        <_>
          14 10 23 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 22 14 -1.</_>
        <_>
          11 1 11 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 18 15 -1.</_>
        <_>
          6 6 6 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 18 43 4 -1.</_>
        <_>
          0 20 43 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          22 13 14 2 -1.</_>
        <_>
          22 14 14 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          29 7 6 7 -1.</_>
        <_>
          31 9 2 7 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          14 3 17 8 -1.</_>
        <_>
          14 5 17 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 5 10 6 -1.</_>
        <_>
          17 8 10 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 10 42 2 -1.</_>
        <_>
          6 11 42 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 0 13 8 -1.</_>
        <_>
          16 2 13 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          38 5 12 14 -1.</_>
        <_>
          44 5 6 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          31 3 15 8 -1.</_>
        <_>
          31 7 15 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 19 25 3 -1.</_>
        <_>
          18 20 25 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 3 7 4 -1.</_>
        <_>
          14 5 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          35 15 12 6 -1.</_>
        <_>
          35 17 12 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          28 8 5 8 -1.</_>
        <_>
          26 10 5 4 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          20 1 8 2 -1.</_>
        <_>
          20 1 4 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          25 0 13 3 -1.</_>
        <_>
          25 1 13 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          42 3 8 8 -1.</_>
        <_>
          42 3 4 4 2.</_>
        <_>
          46 7 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          23 2 10 2 -1.</_>
        <_>
          23 3 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 2 27 4 -1.</_>
        <_>
          10 3 27 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          25 1 3 2 -1.</_>
        <_>
          25 2 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 11 44 4 -1.</_>
        <_>
          6 12 44 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 20 20 2 -1.</_>
        <_>
          4 21 20 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 2 8 10 -1.</_>
        <_>
          7 2 4 5 2.</_>
        <_>
          11 7 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 13 12 2 -1.</_>
        <_>
          11 14 12 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 1 37 10 -1.</_>
        <_>
          7 6 37 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 12 38 3 -1.</_>
        <_>
          6 13 38 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 16 31 6 -1.</_>
        <_>
          13 19 31 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 0 11 4 -1.</_>
        <_>
          20 1 11 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          33 4 10 6 -1.</_>
        <_>
          33 4 5 3 2.</_>
        <_>
          38 7 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          25 14 16 6 -1.</_>
        <_>
          25 14 8 3 2.</_>
        <_>
          33 17 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 6 11 4 -1.</_>
        <_>
          5 8 11 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 10 17 2 -1.</_>
        <_>
          17 11 17 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 16 18 -1.</_>
        <_>
          8 2 8 18 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          23 9 4 4 -1.</_>
        <_>
          23 11 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 11 27 4 -1.</_>
        <_>
          11 12 27 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          26 7 24 15 -1.</_>
        <_>
          32 7 12 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 5 12 2 -1.</_>
        <_>
          23 5 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 16 5 4 -1.</_>
        <_>
          11 17 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 2 14 4 -1.</_>
        <_>
          19 3 14 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 2 8 2 -1.</_>
        <_>
          19 3 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 1 30 10 -1.</_>
        <_>
          29 1 10 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          22 6 12 1 -1.</_>
        <_>
          28 6 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 8 12 12 -1.</_>
        <_>
          17 12 4 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 16 14 6 -1.</_>
        <_>
          7 16 7 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 14 15 8 -1.</_>
        <_>
          7 16 15 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          30 0 6 8 -1.</_>
        <_>
          30 4 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 2 5 2 -1.</_>
        <_>
          21 3 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 20 25 2 -1.</_>
        <_>
          21 21 25 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          27 8 9 12 -1.</_>
        <_>
          27 12 9 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 8 29 2 -1.</_>
        <_>
          11 9 29 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 13 12 -1.</_>
        <_>
          13 4 13 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 0 24 7 -1.</_>
        <_>
          28 0 8 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 12 22 3 -1.</_>
        <_>
          19 13 22 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          25 3 3 6 -1.</_>
        <_>
          25 3 3 3 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          9 13 34 2 -1.</_>
        <_>
          9 14 34 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          23 9 6 4 -1.</_>
        <_>
          22 10 6 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 11 38 3 -1.</_>
        <_>
          6 12 38 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          42 16 8 2 -1.</_>
        <_>
          46 16 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 7 21 3 -1.</_>
        <_>
          18 8 21 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 2 21 8 -1.</_>
        <_>
          15 6 21 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          30 8 5 8 -1.</_>
        <_>
          30 12 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 2 10 2 -1.</_>
        <_>
          19 3 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 15 25 4 -1.</_>
        <_>
          12 17 25 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 5 13 6 -1.</_>
        <_>
          6 8 13 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 4 7 3 -1.</_>
        <_>
          17 5 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 3 44 1 -1.</_>
        <_>
          15 3 22 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          24 8 4 6 -1.</_>
        <_>
          24 11 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 19 18 3 -1.</_>
        <_>
          15 20 18 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 3 16 18 -1.</_>
        <_>
          20 12 16 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 2 8 2 -1.</_>
        <_>
          19 2 4 1 2.</_>
        <_>
          23 3 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 16 18 6 -1.</_>
        <_>
          6 18 6 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          25 15 16 4 -1.</_>
        <_>
          25 17 16 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          30 4 3 12 -1.</_>
        <_>
          30 10 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 16 4 -1.</_>
        <_>
          0 2 8 2 2.</_>
        <_>
          8 4 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 0 10 3 -1.</_>
        <_>
          21 1 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          26 1 6 6 -1.</_>
        <_>
          26 3 6 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 15 14 7 -1.</_>
        <_>
          7 15 7 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          40 0 5 9 -1.</_>
        <_>
          37 3 5 3 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          15 4 15 6 -1.</_>
        <_>
          15 6 15 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 1 15 9 -1.</_>
        <_>
          21 4 5 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 8 2 8 -1.</_>
        <_>
          20 12 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 9 33 3 -1.</_>
        <_>
          11 10 33 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          23 12 12 6 -1.</_>
        <_>
          27 14 4 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 12 12 2 -1.</_>
        <_>
          19 13 12 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          30 20 14 2 -1.</_>
        <_>
          30 21 14 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          35 0 14 8 -1.</_>
        <_>
          35 0 7 4 2.</_>
        <_>
          42 4 7 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 0 12 12 -1.</_>
        <_>
          18 4 12 4 3.</_></rects>
      <tilted>0</tilted></_></features></cascade>
</opencv_storage>
