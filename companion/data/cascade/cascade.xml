<?xml version="1.0"?>
<opencv_storage>
<cascade type_id="opencv-cascade-classifier">
  <stageType>BOOST</stageType>
  <featureType>HAAR</featureType>
  <height>24</height>
  <width>24</width>
  <stageParams>
    <boostType>GAB</boostType>
    <minHitRate>0.999</minHitRate>
    <maxFalseAlarm>0.5</maxFalseAlarm>
    <weightTrimRate>1.</weightTrimRate>
    <maxDepth>1</maxDepth>
    <maxWeakCount>120</maxWeakCount></stageParams>
  <featureParams>
    <maxCatCount>0</maxCatCount>
    <featSize>1</featSize>
    <mode>CORE</mode></featureParams>
  <stageNum>20</stageNum>
  <stages>
    <!-- stage 0 -->
    <_>
      <maxWeakCount>4</maxWeakCount>
      <stageThreshold>-1.7456121444702148</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 0 0.043955426663160324</internalNodes>
          <leafValues>-0.8962683081626892 0.7071934342384338</leafValues></_>
        <_>
          <internalNodes>0 -1 1 0.06936265528202057</internalNodes>
          <leafValues>-0.7656019926071167 0.6268941164016724</leafValues></_>
        <_>
          <internalNodes>0 -1 2 -0.044581338763237</internalNodes>
          <leafValues>0.4973532259464264 -0.6720219254493713</leafValues></_>
        <_>
          <internalNodes>0 -1 3 -0.0683264508843422</internalNodes>
          <leafValues>0.5883800387382507 -0.5611454844474792</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>7</maxWeakCount>
      <stageThreshold>-1.8874541521072388</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 4 0.034744054079055786</internalNodes>
          <leafValues>-0.851468026638031 0.48285993933677673</leafValues></_>
        <_>
          <internalNodes>0 -1 5 -0.02325936034321785</internalNodes>
          <leafValues>0.712225079536438 -0.5855623483657837</leafValues></_>
        <_>
          <internalNodes>0 -1 6 0.024337850511074066</internalNodes>
          <leafValues>-0.4869700074195862 0.6685076355934143</leafValues></_>
        <_>
          <internalNodes>0 -1 7 -0.014377178624272346</internalNodes>
          <leafValues>0.4194745719432831 -0.7963472604751587</leafValues></_>
        <_>
          <internalNodes>0 -1 8 0.020065423101186752</internalNodes>
          <leafValues>-0.6583184003829956 0.4112185835838318</leafValues></_>
        <_>
          <internalNodes>0 -1 9 -0.006336372345685959</internalNodes>
          <leafValues>0.6296409368515015 -0.40668654441833496</leafValues></_>
        <_>
          <internalNodes>0 -1 10 0.019078083336353302</internalNodes>
          <leafValues>-0.3873603940010071 0.6970077157020569</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>10</maxWeakCount>
      <stageThreshold>-2.2555131912231445</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 11 0.026935599744319916</internalNodes>
          <leafValues>-0.8561168313026428 0.4455495774745941</leafValues></_>
        <_>
          <internalNodes>0 -1 12 0.028390586376190186</internalNodes>
          <leafValues>-0.5215769410133362 0.6402378082275391</leafValues></_>
        <_>
          <internalNodes>0 -1 13 -0.06130991503596306</internalNodes>
          <leafValues>0.5256314873695374 -0.5947452187538147</leafValues></_>
        <_>
          <internalNodes>0 -1 14 -0.01709708757698536</internalNodes>
          <leafValues>0.6215051412582397 -0.45204639434814453</leafValues></_>
        <_>
          <internalNodes>0 -1 15 -0.016603384166955948</internalNodes>
          <leafValues>0.3476162552833557 -0.736423134803772</leafValues></_>
        <_>
          <internalNodes>0 -1 16 -0.052522968500852585</internalNodes>
          <leafValues>0.5411158800125122 -0.48992955684661865</leafValues></_>
        <_>
          <internalNodes>0 -1 17 0.025949794799089432</internalNodes>
          <leafValues>-0.2545660436153412 0.6803041696548462</leafValues></_>
        <_>
          <internalNodes>0 -1 18 0.045566294342279434</internalNodes>
          <leafValues>-0.2514941394329071 0.6143519878387451</leafValues></_>
        <_>
          <internalNodes>0 -1 19 -0.04049478843808174</internalNodes>
          <leafValues>0.47273725271224976 -0.3340293765068054</leafValues></_>
        <_>
          <internalNodes>0 -1 20 0.037289589643478394</internalNodes>
          <leafValues>-0.22796665132045746 0.7056271433830261</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>13</maxWeakCount>
      <stageThreshold>-2.229318857192993</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 21 0.0295551810413599</internalNodes>
          <leafValues>-0.7922077775001526 0.35260117053985596</leafValues></_>
        <_>
          <internalNodes>0 -1 22 -0.005355563946068287</internalNodes>
          <leafValues>0.5748411417007446 -0.4905361235141754</leafValues></_>
        <_>
          <internalNodes>0 -1 23 -0.0546848326921463</internalNodes>
          <leafValues>0.5895727872848511 -0.43772974610328674</leafValues></_>
        <_>
          <internalNodes>0 -1 24 0.005007924512028694</internalNodes>
          <leafValues>-0.44747093319892883 0.5294331908226013</leafValues></_>
        <_>
          <internalNodes>0 -1 25 -0.053720854222774506</internalNodes>
          <leafValues>0.4369819164276123 -0.44746869802474976</leafValues></_>
        <_>
          <internalNodes>0 -1 26 -0.0032916406635195017</internalNodes>
          <leafValues>0.46347302198410034 -0.3888802230358124</leafValues></_>
        <_>
          <internalNodes>0 -1 27 -0.018456388264894485</internalNodes>
          <leafValues>0.5853674411773682 -0.31052765250205994</leafValues></_>
        <_>
          <internalNodes>0 -1 28 -0.015389297157526016</internalNodes>
          <leafValues>0.259736567735672 -0.6790563464164734</leafValues></_>
        <_>
          <internalNodes>0 -1 29 -0.08388027548789978</internalNodes>
          <leafValues>-0.726254940032959 0.17423172295093536</leafValues></_>
        <_>
          <internalNodes>0 -1 30 -0.05016816034913063</internalNodes>
          <leafValues>0.41506534814834595 -0.3153409957885742</leafValues></_>
        <_>
          <internalNodes>0 -1 31 -0.002625944558531046</internalNodes>
          <leafValues>0.38009586930274963 -0.338951975107193</leafValues></_>
        <_>
          <internalNodes>0 -1 32 -0.003392461920157075</internalNodes>
          <leafValues>0.5084848403930664 -0.3162311911582947</leafValues></_>
        <_>
          <internalNodes>0 -1 33 -0.009354613721370697</internalNodes>
          <leafValues>0.5884099006652832 -0.2416984736919403</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>12</maxWeakCount>
      <stageThreshold>-2.08776593208313</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 34 -0.025812773033976555</internalNodes>
          <leafValues>0.7026143670082092 -0.3097982704639435</leafValues></_>
        <_>
          <internalNodes>0 -1 35 -0.05619388818740845</internalNodes>
          <leafValues>0.39932435750961304 -0.5469270348548889</leafValues></_>
        <_>
          <internalNodes>0 -1 36 0.028841914609074593</internalNodes>
          <leafValues>-0.5851542353630066 0.39234504103660583</leafValues></_>
        <_>
          <internalNodes>0 -1 37 -0.019484948366880417</internalNodes>
          <leafValues>0.5453266501426697 -0.3597092628479004</leafValues></_>
        <_>
          <internalNodes>0 -1 38 0.041019901633262634</internalNodes>
          <leafValues>-0.2487923800945282 0.7118592858314514</leafValues></_>
        <_>
          <internalNodes>0 -1 39 -0.020628955215215683</internalNodes>
          <leafValues>0.4409159719944 -0.3705903887748718</leafValues></_>
        <_>
          <internalNodes>0 -1 40 0.023303143680095673</internalNodes>
          <leafValues>-0.6891149878501892 0.25160518288612366</leafValues></_>
        <_>
          <internalNodes>0 -1 41 -0.01897764578461647</internalNodes>
          <leafValues>0.5060689449310303 -0.3046627640724182</leafValues></_>
        <_>
          <internalNodes>0 -1 42 0.04843548685312271</internalNodes>
          <leafValues>0.19386924803256989 -0.7187746167182922</leafValues></_>
        <_>
          <internalNodes>0 -1 43 0.1004176139831543</internalNodes>
          <leafValues>0.12104393541812897 -0.8209143280982971</leafValues></_>
        <_>
          <internalNodes>0 -1 44 -0.0706818699836731</internalNodes>
          <leafValues>-0.6676650643348694 0.14376649260520935</leafValues></_>
        <_>
          <internalNodes>0 -1 45 -0.026762118563055992</internalNodes>
          <leafValues>0.6036887764930725 -0.2026999592781067</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>15</maxWeakCount>
      <stageThreshold>-1.7595294713974</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 46 -0.057900018990039825</internalNodes>
          <leafValues>0.3463788628578186 -0.5642458200454712</leafValues></_>
        <_>
          <internalNodes>0 -1 47 0.04223932698369026</internalNodes>
          <leafValues>-0.3190632164478302 0.6499733328819275</leafValues></_>
        <_>
          <internalNodes>0 -1 48 0.02634229138493538</internalNodes>
          <leafValues>-0.25056159496307373 0.6931685209274292</leafValues></_>
        <_>
          <internalNodes>0 -1 49 0.043280333280563354</internalNodes>
          <leafValues>-0.7072566747665405 0.25670987367630005</leafValues></_>
        <_>
          <internalNodes>0 -1 50 -0.0245308056473732</internalNodes>
          <leafValues>0.3528900444507599 -0.47300195693969727</leafValues></_>
        <_>
          <internalNodes>0 -1 51 0.05018533393740654</internalNodes>
          <leafValues>-0.22772720456123352 0.6614934206008911</leafValues></_>
        <_>
          <internalNodes>0 -1 52 0.03861454874277115</internalNodes>
          <leafValues>-0.23284350335597992 0.5661599040031433</leafValues></_>
        <_>
          <internalNodes>0 -1 53 0.012513674795627594</internalNodes>
          <leafValues>-0.7384918928146362 0.212202250957489</leafValues></_>
        <_>
          <internalNodes>0 -1 54 -0.01085575856268406</internalNodes>
          <leafValues>0.4338882863521576 -0.32668882608413696</leafValues></_>
        <_>
          <internalNodes>0 -1 55 -0.021893519908189774</internalNodes>
          <leafValues>0.22906741499900818 -0.5796701312065125</leafValues></_>
        <_>
          <internalNodes>0 -1 56 -0.09015102684497833</internalNodes>
          <leafValues>-0.7085348963737488 0.16087308526039124</leafValues></_>
        <_>
          <internalNodes>0 -1 57 -0.01303357258439064</internalNodes>
          <leafValues>0.5232662558555603 -0.23409445583820343</leafValues></_>
        <_>
          <internalNodes>0 -1 58 0.10884981602430344</internalNodes>
          <leafValues>0.13310757279396057 -0.9197981357574463</leafValues></_>
        <_>
          <internalNodes>0 -1 59 -0.010901585221290588</internalNodes>
          <leafValues>0.6377226710319519 -0.21064987778663635</leafValues></_>
        <_>
          <internalNodes>0 -1 60 0.013735800981521606</internalNodes>
          <leafValues>-0.3102223873138428 0.34181511402130127</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 6 -->
    <_>
      <maxWeakCount>18</maxWeakCount>
      <stageThreshold>-1.9534226655960083</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 61 -0.019019564613699913</internalNodes>
          <leafValues>0.5842460989952087 -0.3252043128013611</leafValues></_>
        <_>
          <internalNodes>0 -1 62 -0.03973786532878876</internalNodes>
          <leafValues>0.2969213128089905 -0.5914862155914307</leafValues></_>
        <_>
          <internalNodes>0 -1 63 -0.019770661368966103</internalNodes>
          <leafValues>0.45464712381362915 -0.3684828579425812</leafValues></_>
        <_>
          <internalNodes>0 -1 64 0.045033738017082214</internalNodes>
          <leafValues>-0.28293704986572266 0.5633634924888611</leafValues></_>
        <_>
          <internalNodes>0 -1 65 0.02082037925720215</internalNodes>
          <leafValues>-0.18587233126163483 0.6655586957931519</leafValues></_>
        <_>
          <internalNodes>0 -1 66 -0.020327763631939888</internalNodes>
          <leafValues>0.47960415482521057 -0.2648780941963196</leafValues></_>
        <_>
          <internalNodes>0 -1 67 -0.007343169767409563</internalNodes>
          <leafValues>0.7249126434326172 -0.17181611061096191</leafValues></_>
        <_>
          <internalNodes>0 -1 68 -0.015437012538313866</internalNodes>
          <leafValues>0.22177420556545258 -0.67692631483078</leafValues></_>
        <_>
          <internalNodes>0 -1 69 -0.01820247247815132</internalNodes>
          <leafValues>0.35053378343582153 -0.3422606885433197</leafValues></_>
        <_>
          <internalNodes>0 -1 70 -0.0046615079045295715</internalNodes>
          <leafValues>0.5463906526565552 -0.21023239195346832</leafValues></_>
        <_>
          <internalNodes>0 -1 71 0.04459083825349808</internalNodes>
          <leafValues>-0.20334462821483612 0.49951204657554626</leafValues></_>
        <_>
          <internalNodes>0 -1 72 -0.0030491058714687824</internalNodes>
          <leafValues>0.4010380506515503 -0.30729180574417114</leafValues></_>
        <_>
          <internalNodes>0 -1 73 -0.005062988493591547</internalNodes>
          <leafValues>0.45177263021469116 -0.22281813621520996</leafValues></_>
        <_>
          <internalNodes>0 -1 74 -0.1139727532863617</internalNodes>
          <leafValues>-0.8941483497619629 0.11613870412111282</leafValues></_>
        <_>
          <internalNodes>0 -1 75 0.02175704576075077</internalNodes>
          <leafValues>-0.29809415340423584 0.33809810876846313</leafValues></_>
        <_>
          <internalNodes>0 -1 76 0.021960873156785965</internalNodes>
          <leafValues>-0.36541256308555603 0.2637632489204407</leafValues></_>
        <_>
          <internalNodes>0 -1 77 0.06844820082187653</internalNodes>
          <leafValues>0.13300630450248718 -0.7863984704017639</leafValues></_>
        <_>
          <internalNodes>0 -1 78 -0.003435783088207245</internalNodes>
          <leafValues>0.27337029576301575 -0.34753328561782837</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 7 -->
    <_>
      <maxWeakCount>17</maxWeakCount>
      <stageThreshold>-1.570638656616211</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 79 -0.024947550147771835</internalNodes>
          <leafValues>0.5621512532234192 -0.3039737939834595</leafValues></_>
        <_>
          <internalNodes>0 -1 80 0.05231967568397522</internalNodes>
          <leafValues>-0.22629153728485107 0.6764438152313232</leafValues></_>
        <_>
          <internalNodes>0 -1 81 0.02521296963095665</internalNodes>
          <leafValues>-0.21568860113620758 0.590920627117157</leafValues></_>
        <_>
          <internalNodes>0 -1 82 -0.034437283873558044</internalNodes>
          <leafValues>0.5546391010284424 -0.21749787032604218</leafValues></_>
        <_>
          <internalNodes>0 -1 83 -0.03691349923610687</internalNodes>
          <leafValues>0.29795581102371216 -0.3919049799442291</leafValues></_>
        <_>
          <internalNodes>0 -1 84 0.05278845876455307</internalNodes>
          <leafValues>-0.18579727411270142 0.616986095905304</leafValues></_>
        <_>
          <internalNodes>0 -1 85 -0.028838183730840683</internalNodes>
          <leafValues>0.1923770010471344 -0.6265665292739868</leafValues></_>
        <_>
          <internalNodes>0 -1 86 -0.01755356416106224</internalNodes>
          <leafValues>0.49256840348243713 -0.2375776618719101</leafValues></_>
        <_>
          <internalNodes>0 -1 87 -0.0564761608839035</internalNodes>
          <leafValues>-0.6876477599143982 0.15967957675457</leafValues></_>
        <_>
          <internalNodes>0 -1 88 -0.04640395939350128</internalNodes>
          <leafValues>-0.7567083239555359 0.12809854745864868</leafValues></_>
        <_>
          <internalNodes>0 -1 89 -0.025392994284629822</internalNodes>
          <leafValues>0.5602664947509766 -0.20706340670585632</leafValues></_>
        <_>
          <internalNodes>0 -1 90 -0.00333647383376956</internalNodes>
          <leafValues>0.31584250926971436 -0.3066968619823456</leafValues></_>
        <_>
          <internalNodes>0 -1 91 0.014004319906234741</internalNodes>
          <leafValues>-0.15602834522724152 0.6611077189445496</leafValues></_>
        <_>
          <internalNodes>0 -1 92 -0.010226585902273655</internalNodes>
          <leafValues>0.7246886491775513 -0.11691174656152725</leafValues></_>
        <_>
          <internalNodes>0 -1 93 0.013383414596319199</internalNodes>
          <leafValues>-0.4227152168750763 0.2307330220937729</leafValues></_>
        <_>
          <internalNodes>0 -1 94 0.05765794962644577</internalNodes>
          <leafValues>0.11318644136190414 -0.781451404094696</leafValues></_>
        <_>
          <internalNodes>0 -1 95 -0.019805975258350372</internalNodes>
          <leafValues>0.44722041487693787 -0.19649112224578857</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 8 -->
    <_>
      <maxWeakCount>26</maxWeakCount>
      <stageThreshold>-1.9101102352142334</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 96 0.021767685189843178</internalNodes>
          <leafValues>-0.2667454481124878 0.5414720177650452</leafValues></_>
        <_>
          <internalNodes>0 -1 97 0.06199738383293152</internalNodes>
          <leafValues>-0.20866551995277405 0.6457361578941345</leafValues></_>
        <_>
          <internalNodes>0 -1 98 -0.024141520261764526</internalNodes>
          <leafValues>0.5587617754936218 -0.20599263906478882</leafValues></_>
        <_>
          <internalNodes>0 -1 99 -0.05906951427459717</internalNodes>
          <leafValues>0.47405868768692017 -0.24884435534477234</leafValues></_>
        <_>
          <internalNodes>0 -1 100 -0.01590788923203945</internalNodes>
          <leafValues>0.47221511602401733 -0.2265239655971527</leafValues></_>
        <_>
          <internalNodes>0 -1 101 -0.016645338386297226</internalNodes>
          <leafValues>0.17945708334445953 -0.6219196319580078</leafValues></_>
        <_>
          <internalNodes>0 -1 102 -0.053971946239471436</internalNodes>
          <leafValues>0.21655672788619995 -0.43900251388549805</leafValues></_>
        <_>
          <internalNodes>0 -1 103 -0.029708629474043846</internalNodes>
          <leafValues>-0.7669703364372253 0.10996917635202408</leafValues></_>
        <_>
          <internalNodes>0 -1 104 -0.004378114361315966</internalNodes>
          <leafValues>-0.8359087705612183 0.08229123800992966</leafValues></_>
        <_>
          <internalNodes>0 -1 104 0.0030711176805198193</internalNodes>
          <leafValues>0.10557808727025986 -0.7193440794944763</leafValues></_>
        <_>
          <internalNodes>0 -1 105 0.06376071274280548</internalNodes>
          <leafValues>0.11631955951452255 -0.6464906334877014</leafValues></_>
        <_>
          <internalNodes>0 -1 106 0.058726727962493896</internalNodes>
          <leafValues>-0.18967054784297943 0.4704090654850006</leafValues></_>
        <_>
          <internalNodes>0 -1 107 -0.003447949420660734</internalNodes>
          <leafValues>0.3739947974681854 -0.29982060194015503</leafValues></_>
        <_>
          <internalNodes>0 -1 108 -0.01685056835412979</internalNodes>
          <leafValues>0.5179126262664795 -0.16453692317008972</leafValues></_>
        <_>
          <internalNodes>0 -1 109 0.017453333362936974</internalNodes>
          <leafValues>-0.6182449460029602 0.1415279656648636</leafValues></_>
        <_>
          <internalNodes>0 -1 110 -0.000535988190677017</internalNodes>
          <leafValues>0.21095357835292816 -0.3617032766342163</leafValues></_>
        <_>
          <internalNodes>0 -1 111 0.05958596616983414</internalNodes>
          <leafValues>0.11355353891849518 -0.6569763422012329</leafValues></_>
        <_>
          <internalNodes>0 -1 112 0.015987902879714966</internalNodes>
          <leafValues>-0.1273520588874817 0.6049561500549316</leafValues></_>
        <_>
          <internalNodes>0 -1 113 0.03885016590356827</internalNodes>
          <leafValues>-0.15189780294895172 0.5260259509086609</leafValues></_>
        <_>
          <internalNodes>0 -1 113 -0.028392627835273743</internalNodes>
          <leafValues>0.5040305256843567 -0.13175180554389954</leafValues></_>
        <_>
          <internalNodes>0 -1 114 -0.020270392298698425</internalNodes>
          <leafValues>0.600502073764801 -0.09903363883495331</leafValues></_>
        <_>
          <internalNodes>0 -1 114 0.014066692441701889</internalNodes>
          <leafValues>-0.17118529975414276 0.46153712272644043</leafValues></_>
        <_>
          <internalNodes>0 -1 115 -0.029246043413877487</internalNodes>
          <leafValues>0.4944359362125397 -0.1396259367465973</leafValues></_>
        <_>
          <internalNodes>0 -1 116 0.010343163274228573</internalNodes>
          <leafValues>-0.23746483027935028 0.31648552417755127</leafValues></_>
        <_>
          <internalNodes>0 -1 28 -0.013363506644964218</internalNodes>
          <leafValues>0.12703557312488556 -0.5400313138961792</leafValues></_>
        <_>
          <internalNodes>0 -1 117 0.05139119178056717</internalNodes>
          <leafValues>-0.14189672470092773 0.5539932250976562</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 9 -->
    <_>
      <maxWeakCount>23</maxWeakCount>
      <stageThreshold>-1.6927052736282349</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 118 0.05313190817832947</internalNodes>
          <leafValues>-0.254451185464859 0.5095708966255188</leafValues></_>
        <_>
          <internalNodes>0 -1 119 0.009815335273742676</internalNodes>
          <leafValues>-0.20466509461402893 0.5792224407196045</leafValues></_>
        <_>
          <internalNodes>0 -1 120 -0.020803309977054596</internalNodes>
          <leafValues>0.4451821744441986 -0.26167014241218567</leafValues></_>
        <_>
          <internalNodes>0 -1 121 -0.04387003928422928</internalNodes>
          <leafValues>0.2996886670589447 -0.395611047744751</leafValues></_>
        <_>
          <internalNodes>0 -1 122 0.024146683514118195</internalNodes>
          <leafValues>-0.4388226270675659 0.2642265260219574</leafValues></_>
        <_>
          <internalNodes>0 -1 123 0.013994704931974411</internalNodes>
          <leafValues>-0.44074884057044983 0.2136889100074768</leafValues></_>
        <_>
          <internalNodes>0 -1 124 0.01674385368824005</internalNodes>
          <leafValues>-0.1485598236322403 0.6638928055763245</leafValues></_>
        <_>
          <internalNodes>0 -1 125 0.03311973810195923</internalNodes>
          <leafValues>0.13550332188606262 -0.773795485496521</leafValues></_>
        <_>
          <internalNodes>0 -1 126 0.009671173989772797</internalNodes>
          <leafValues>0.09519825875759125 -0.7842552065849304</leafValues></_>
        <_>
          <internalNodes>0 -1 127 -0.09397831559181213</internalNodes>
          <leafValues>-0.6173412799835205 0.12231510132551193</leafValues></_>
        <_>
          <internalNodes>0 -1 128 0.06369280815124512</internalNodes>
          <leafValues>-0.1669374406337738 0.5503239035606384</leafValues></_>
        <_>
          <internalNodes>0 -1 129 -0.012773408554494381</internalNodes>
          <leafValues>0.3041467070579529 -0.2486904263496399</leafValues></_>
        <_>
          <internalNodes>0 -1 130 -0.0069007668644189835</internalNodes>
          <leafValues>0.5794835090637207 -0.1321614533662796</leafValues></_>
        <_>
          <internalNodes>0 -1 131 -0.0023430632427334785</internalNodes>
          <leafValues>-0.66860032081604 0.12366410344839096</leafValues></_>
        <_>
          <internalNodes>0 -1 132 0.024737536907196045</internalNodes>
          <leafValues>0.09001199901103973 -0.7764068841934204</leafValues></_>
        <_>
          <internalNodes>0 -1 133 0.03488200902938843</internalNodes>
          <leafValues>-0.2093805968761444 0.40038880705833435</leafValues></_>
        <_>
          <internalNodes>0 -1 134 -0.004082199186086655</internalNodes>
          <leafValues>0.32485005259513855 -0.2553746700286865</leafValues></_>
        <_>
          <internalNodes>0 -1 135 0.1135619729757309</internalNodes>
          <leafValues>0.09693440794944763 -0.7724025845527649</leafValues></_>
        <_>
          <internalNodes>0 -1 136 0.06088190898299217</internalNodes>
          <leafValues>-0.35725781321525574 0.17770342528820038</leafValues></_>
        <_>
          <internalNodes>0 -1 137 0.0070528555661439896</internalNodes>
          <leafValues>-0.18163122236728668 0.3951469957828522</leafValues></_>
        <_>
          <internalNodes>0 -1 138 0.0035791974514722824</internalNodes>
          <leafValues>0.11029236763715744 -0.6841705441474915</leafValues></_>
        <_>
          <internalNodes>0 -1 139 0.028261566534638405</internalNodes>
          <leafValues>-0.1304897964000702 0.6142634749412537</leafValues></_>
        <_>
          <internalNodes>0 -1 140 -0.04808659106492996</internalNodes>
          <leafValues>-0.5519476532936096 0.13584034144878387</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 10 -->
    <_>
      <maxWeakCount>31</maxWeakCount>
      <stageThreshold>-1.877428412437439</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 141 -0.04528353363275528</internalNodes>
          <leafValues>0.21988263726234436 -0.5775158405303955</leafValues></_>
        <_>
          <internalNodes>0 -1 142 -0.03443872928619385</internalNodes>
          <leafValues>0.4243115484714508 -0.2255057543516159</leafValues></_>
        <_>
          <internalNodes>0 -1 143 0.011182934045791626</internalNodes>
          <leafValues>-0.635404646396637 0.14350323379039764</leafValues></_>
        <_>
          <internalNodes>0 -1 144 0.07078108936548233</internalNodes>
          <leafValues>-0.15398336946964264 0.6462488770484924</leafValues></_>
        <_>
          <internalNodes>0 -1 145 0.04350130259990692</internalNodes>
          <leafValues>-0.1860242486000061 0.44541093707084656</leafValues></_>
        <_>
          <internalNodes>0 -1 146 0.004038950894027948</internalNodes>
          <leafValues>-0.338107705116272 0.2785380482673645</leafValues></_>
        <_>
          <internalNodes>0 -1 147 0.08202764391899109</internalNodes>
          <leafValues>0.09680989384651184 -0.7763973474502563</leafValues></_>
        <_>
          <internalNodes>0 -1 148 0.04160694405436516</internalNodes>
          <leafValues>-0.583918035030365 0.11282677203416824</leafValues></_>
        <_>
          <internalNodes>0 -1 149 0.0562017448246479</internalNodes>
          <leafValues>0.09078981727361679 -0.757270872592926</leafValues></_>
        <_>
          <internalNodes>0 -1 150 -0.011509550735354424</internalNodes>
          <leafValues>-0.7713693976402283 0.07117395102977753</leafValues></_>
        <_>
          <internalNodes>0 -1 150 0.010129193775355816</internalNodes>
          <leafValues>0.09523219615221024 -0.7155492901802063</leafValues></_>
        <_>
          <internalNodes>0 -1 151 0.007878310978412628</internalNodes>
          <leafValues>-0.1488800048828125 0.5178217887878418</leafValues></_>
        <_>
          <internalNodes>0 -1 152 -0.053479939699172974</internalNodes>
          <leafValues>0.3505159318447113 -0.19439326226711273</leafValues></_>
        <_>
          <internalNodes>0 -1 153 0.02630237303674221</internalNodes>
          <leafValues>-0.1309211701154709 0.5082836747169495</leafValues></_>
        <_>
          <internalNodes>0 -1 154 0.025619663298130035</internalNodes>
          <leafValues>-0.14170801639556885 0.49864205718040466</leafValues></_>
        <_>
          <internalNodes>0 -1 155 -0.0023023923859000206</internalNodes>
          <leafValues>0.27434685826301575 -0.25611618161201477</leafValues></_>
        <_>
          <internalNodes>0 -1 156 -0.020786188542842865</internalNodes>
          <leafValues>0.3871431350708008 -0.21430693566799164</leafValues></_>
        <_>
          <internalNodes>0 -1 157 -0.00577695295214653</internalNodes>
          <leafValues>0.5132570266723633 -0.13126756250858307</leafValues></_>
        <_>
          <internalNodes>0 -1 158 -0.03113369084894657</internalNodes>
          <leafValues>0.5965144038200378 -0.11313941329717636</leafValues></_>
        <_>
          <internalNodes>0 -1 159 0.04004625976085663</internalNodes>
          <leafValues>-0.1753905862569809 0.43986034393310547</leafValues></_>
        <_>
          <internalNodes>0 -1 157 0.003922085743397474</internalNodes>
          <leafValues>-0.1668621003627777 0.43856868147850037</leafValues></_>
        <_>
          <internalNodes>0 -1 160 -0.005004948936402798</internalNodes>
          <leafValues>-0.7899052500724792 0.08616137504577637</leafValues></_>
        <_>
          <internalNodes>0 -1 160 0.002915814984589815</internalNodes>
          <leafValues>0.09490331262350082 -0.6414344906806946</leafValues></_>
        <_>
          <internalNodes>0 -1 161 0.0069372509606182575</internalNodes>
          <leafValues>-0.1937848925590515 0.37048423290252686</leafValues></_>
        <_>
          <internalNodes>0 -1 162 -0.030328862369060516</internalNodes>
          <leafValues>0.2828957140445709 -0.21970520913600922</leafValues></_>
        <_>
          <internalNodes>0 -1 163 -0.019845975562930107</internalNodes>
          <leafValues>0.19144147634506226 -0.36973482370376587</leafValues></_>
        <_>
          <internalNodes>0 -1 164 -0.0886089950799942</internalNodes>
          <leafValues>-0.6741992831230164 0.10267506539821625</leafValues></_>
        <_>
          <internalNodes>0 -1 165 -0.028167638927698135</internalNodes>
          <leafValues>0.5784969925880432 -0.1504254788160324</leafValues></_>
        <_>
          <internalNodes>0 -1 166 -0.0030436543747782707</internalNodes>
          <leafValues>0.2486284375190735 -0.2693597972393036</leafValues></_>
        <_>
          <internalNodes>0 -1 167 -0.04051246494054794</internalNodes>
          <leafValues>0.3197757303714752 -0.20388364791870117</leafValues></_>
        <_>
          <internalNodes>0 -1 168 0.03548082709312439</internalNodes>
          <leafValues>-0.14846710860729218 0.40301868319511414</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 11 -->
    <_>
      <maxWeakCount>30</maxWeakCount>
      <stageThreshold>-1.8388046026229858</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 169 -0.0035498084034770727</internalNodes>
          <leafValues>0.2906638979911804 -0.3687494099140167</leafValues></_>
        <_>
          <internalNodes>0 -1 170 -0.0239567793905735</internalNodes>
          <leafValues>0.4473339915275574 -0.23097871243953705</leafValues></_>
        <_>
          <internalNodes>0 -1 171 0.03136860579252243</internalNodes>
          <leafValues>-0.6367531418800354 0.16525818407535553</leafValues></_>
        <_>
          <internalNodes>0 -1 172 0.04605524241924286</internalNodes>
          <leafValues>-0.1697460561990738 0.5649295449256897</leafValues></_>
        <_>
          <internalNodes>0 -1 173 -0.016908207908272743</internalNodes>
          <leafValues>0.534647524356842 -0.16064664721488953</leafValues></_>
        <_>
          <internalNodes>0 -1 174 0.04962911084294319</internalNodes>
          <leafValues>0.1411551833152771 -0.6323812007904053</leafValues></_>
        <_>
          <internalNodes>0 -1 175 -0.012293606996536255</internalNodes>
          <leafValues>0.261536568403244 -0.3197531998157501</leafValues></_>
        <_>
          <internalNodes>0 -1 176 -0.007090305909514427</internalNodes>
          <leafValues>0.27889835834503174 -0.27882763743400574</leafValues></_>
        <_>
          <internalNodes>0 -1 177 0.021192673593759537</internalNodes>
          <leafValues>0.09999220818281174 -0.747150719165802</leafValues></_>
        <_>
          <internalNodes>0 -1 178 0.018222860991954803</internalNodes>
          <leafValues>-0.11876427382230759 0.6721979379653931</leafValues></_>
        <_>
          <internalNodes>0 -1 179 -0.01671193726360798</internalNodes>
          <leafValues>-0.8177375197410583 0.09972555190324783</leafValues></_>
        <_>
          <internalNodes>0 -1 179 0.007921906188130379</internalNodes>
          <leafValues>0.09450693428516388 -0.694646954536438</leafValues></_>
        <_>
          <internalNodes>0 -1 180 0.022903457283973694</internalNodes>
          <leafValues>-0.19076749682426453 0.44711440801620483</leafValues></_>
        <_>
          <internalNodes>0 -1 181 -0.001431226497516036</internalNodes>
          <leafValues>0.38855722546577454 -0.19977447390556335</leafValues></_>
        <_>
          <internalNodes>0 -1 182 -0.006114699877798557</internalNodes>
          <leafValues>0.6588391065597534 -0.10834149271249771</leafValues></_>
        <_>
          <internalNodes>0 -1 183 -0.00468398816883564</internalNodes>
          <leafValues>0.35892292857170105 -0.185128852725029</leafValues></_>
        <_>
          <internalNodes>0 -1 184 0.06042176112532616</internalNodes>
          <leafValues>-0.1489282101392746 0.428328275680542</leafValues></_>
        <_>
          <internalNodes>0 -1 185 0.06547901034355164</internalNodes>
          <leafValues>0.0987875834107399 -0.77012038230896</leafValues></_>
        <_>
          <internalNodes>0 -1 186 -0.0011975319357588887</internalNodes>
          <leafValues>0.17918172478675842 -0.34526392817497253</leafValues></_>
        <_>
          <internalNodes>0 -1 187 -0.05846002325415611</internalNodes>
          <leafValues>0.3479819893836975 -0.1980804055929184</leafValues></_>
        <_>
          <internalNodes>0 -1 188 0.025013912469148636</internalNodes>
          <leafValues>-0.3052476644515991 0.2238876074552536</leafValues></_>
        <_>
          <internalNodes>0 -1 189 0.06792910397052765</internalNodes>
          <leafValues>0.11712991446256638 -0.6711518168449402</leafValues></_>
        <_>
          <internalNodes>0 -1 190 -0.005124286282807589</internalNodes>
          <leafValues>0.30687350034713745 -0.23768025636672974</leafValues></_>
        <_>
          <internalNodes>0 -1 191 -0.005518527235835791</internalNodes>
          <leafValues>0.5560173988342285 -0.12779726088047028</leafValues></_>
        <_>
          <internalNodes>0 -1 192 -0.016579430550336838</internalNodes>
          <leafValues>0.23724624514579773 -0.3094876706600189</leafValues></_>
        <_>
          <internalNodes>0 -1 193 0.03237535059452057</internalNodes>
          <leafValues>-0.13179941475391388 0.5042644143104553</leafValues></_>
        <_>
          <internalNodes>0 -1 194 -0.045958444476127625</internalNodes>
          <leafValues>-0.5641964673995972 0.11904683709144592</leafValues></_>
        <_>
          <internalNodes>0 -1 193 -0.008829519152641296</internalNodes>
          <leafValues>0.4484546482563019 -0.1391185224056244</leafValues></_>
        <_>
          <internalNodes>0 -1 195 0.0017496878281235695</internalNodes>
          <leafValues>0.13155807554721832 -0.47579526901245117</leafValues></_>
        <_>
          <internalNodes>0 -1 196 -0.002965755295008421</internalNodes>
          <leafValues>0.21483410894870758 -0.2874710261821747</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 12 -->
    <_>
      <maxWeakCount>41</maxWeakCount>
      <stageThreshold>-1.938403844833374</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 197 -0.016409849748015404</internalNodes>
          <leafValues>0.32326894998550415 -0.3156551122665405</leafValues></_>
        <_>
          <internalNodes>0 -1 198 -0.019664078950881958</internalNodes>
          <leafValues>0.18620997667312622 -0.5655008554458618</leafValues></_>
        <_>
          <internalNodes>0 -1 199 0.014735192060470581</internalNodes>
          <leafValues>-0.1497679501771927 0.5302085876464844</leafValues></_>
        <_>
          <internalNodes>0 -1 200 -0.0032094295602291822</internalNodes>
          <leafValues>-0.7615016102790833 0.10816002637147903</leafValues></_>
        <_>
          <internalNodes>0 -1 201 0.06408639252185822</internalNodes>
          <leafValues>-0.16657449305057526 0.4571734368801117</leafValues></_>
        <_>
          <internalNodes>0 -1 202 -0.029050007462501526</internalNodes>
          <leafValues>0.3000061810016632 -0.21557483077049255</leafValues></_>
        <_>
          <internalNodes>0 -1 203 0.014376990497112274</internalNodes>
          <leafValues>-0.102566659450531 0.6094353795051575</leafValues></_>
        <_>
          <internalNodes>0 -1 204 0.04495827108621597</internalNodes>
          <leafValues>0.09241673350334167 -0.765881359577179</leafValues></_>
        <_>
          <internalNodes>0 -1 204 -0.04959719255566597</internalNodes>
          <leafValues>-0.6355206370353699 0.09221844375133514</leafValues></_>
        <_>
          <internalNodes>0 -1 205 0.01985171250998974</internalNodes>
          <leafValues>-0.3238574266433716 0.17269638180732727</leafValues></_>
        <_>
          <internalNodes>0 -1 206 0.05963344871997833</internalNodes>
          <leafValues>0.09266089648008347 -0.6880738735198975</leafValues></_>
        <_>
          <internalNodes>0 -1 207 -0.0034932862035930157</internalNodes>
          <leafValues>0.4188791513442993 -0.15229633450508118</leafValues></_>
        <_>
          <internalNodes>0 -1 208 0.006965296342968941</internalNodes>
          <leafValues>-0.1319294571876526 0.43273794651031494</leafValues></_>
        <_>
          <internalNodes>0 -1 209 0.024994438514113426</internalNodes>
          <leafValues>0.08991485089063644 -0.7229286432266235</leafValues></_>
        <_>
          <internalNodes>0 -1 210 0.055778127163648605</internalNodes>
          <leafValues>0.11601250618696213 -0.4589424133300781</leafValues></_>
        <_>
          <internalNodes>0 -1 211 0.014713741838932037</internalNodes>
          <leafValues>-0.20335181057453156 0.306355744600296</leafValues></_>
        <_>
          <internalNodes>0 -1 212 0.01836041733622551</internalNodes>
          <leafValues>-0.10161759704351425 0.5556668043136597</leafValues></_>
        <_>
          <internalNodes>0 -1 213 0.0031988564878702164</internalNodes>
          <leafValues>0.10062865912914276 -0.5823017954826355</leafValues></_>
        <_>
          <internalNodes>0 -1 214 0.003744144458323717</internalNodes>
          <leafValues>-0.41062691807746887 0.1196390688419342</leafValues></_>
        <_>
          <internalNodes>0 -1 215 -0.01515590213239193</internalNodes>
          <leafValues>0.7112046480178833 -0.07622792571783066</leafValues></_>
        <_>
          <internalNodes>0 -1 216 -0.009561877697706223</internalNodes>
          <leafValues>0.23559346795082092 -0.20343920588493347</leafValues></_>
        <_>
          <internalNodes>0 -1 217 -0.004537058062851429</internalNodes>
          <leafValues>-0.738290011882782 0.06363679468631744</leafValues></_>
        <_>
          <internalNodes>0 -1 218 -0.09173967689275742</internalNodes>
          <leafValues>-0.7274744510650635 0.05304156243801117</leafValues></_>
        <_>
          <internalNodes>0 -1 219 0.042278677225112915</internalNodes>
          <leafValues>0.0659218430519104 -0.6133252382278442</leafValues></_>
        <_>
          <internalNodes>0 -1 220 0.006515625864267349</internalNodes>
          <leafValues>-0.08430039137601852 0.6127630472183228</leafValues></_>
        <_>
          <internalNodes>0 -1 221 -0.020673006772994995</internalNodes>
          <leafValues>-0.2683349847793579 0.16857706010341644</leafValues></_>
        <_>
          <internalNodes>0 -1 222 -0.003825259627774358</internalNodes>
          <leafValues>-0.6707664728164673 0.06544323265552521</leafValues></_>
        <_>
          <internalNodes>0 -1 222 0.004324069246649742</internalNodes>
          <leafValues>0.05667804554104805 -0.6974338889122009</leafValues></_>
        <_>
          <internalNodes>0 -1 223 0.014703469350934029</internalNodes>
          <leafValues>-0.46887925267219543 0.08460358530282974</leafValues></_>
        <_>
          <internalNodes>0 -1 224 -0.005673828534781933</internalNodes>
          <leafValues>0.26902562379837036 -0.1718616783618927</leafValues></_>
        <_>
          <internalNodes>0 -1 225 0.04286738857626915</internalNodes>
          <leafValues>0.07114901393651962 -0.6393000483512878</leafValues></_>
        <_>
          <internalNodes>0 -1 226 -0.0915917158126831</internalNodes>
          <leafValues>-0.7946297526359558 0.05242618918418884</leafValues></_>
        <_>
          <internalNodes>0 -1 227 -0.014136411249637604</internalNodes>
          <leafValues>0.27869293093681335 -0.17114870250225067</leafValues></_>
        <_>
          <internalNodes>0 -1 228 -0.0016624642303213477</internalNodes>
          <leafValues>0.19392861425876617 -0.24428234994411469</leafValues></_>
        <_>
          <internalNodes>0 -1 229 -0.09251859039068222</internalNodes>
          <leafValues>-0.6727365255355835 0.07158353179693222</leafValues></_>
        <_>
          <internalNodes>0 -1 230 -0.0035798551980406046</internalNodes>
          <leafValues>0.2432011514902115 -0.19290855526924133</leafValues></_>
        <_>
          <internalNodes>0 -1 200 0.003389967605471611</internalNodes>
          <leafValues>0.06268717348575592 -0.7200965285301208</leafValues></_>
        <_>
          <internalNodes>0 -1 231 -0.0020523681305348873</internalNodes>
          <leafValues>0.3111947476863861 -0.15374884009361267</leafValues></_>
        <_>
          <internalNodes>0 -1 232 -0.0035333679988980293</internalNodes>
          <leafValues>0.21296966075897217 -0.21346262097358704</leafValues></_>
        <_>
          <internalNodes>0 -1 233 0.026373691856861115</internalNodes>
          <leafValues>-0.13378183543682098 0.4207614064216614</leafValues></_>
        <_>
          <internalNodes>0 -1 234 -0.0016605490818619728</internalNodes>
          <leafValues>-0.45745643973350525 0.08902660757303238</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 13 -->
    <_>
      <maxWeakCount>41</maxWeakCount>
      <stageThreshold>-1.845014214515686</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 235 0.04586416482925415</internalNodes>
          <leafValues>-0.5717988610267639 0.18168340623378754</leafValues></_>
        <_>
          <internalNodes>0 -1 236 -0.0022009764797985554</internalNodes>
          <leafValues>0.21086081862449646 -0.39709359407424927</leafValues></_>
        <_>
          <internalNodes>0 -1 237 0.0431722030043602</internalNodes>
          <leafValues>-0.5642790794372559 0.1487543135881424</leafValues></_>
        <_>
          <internalNodes>0 -1 238 -0.027131546288728714</internalNodes>
          <leafValues>0.2791164219379425 -0.28554123640060425</leafValues></_>
        <_>
          <internalNodes>0 -1 239 -0.002269728807732463</internalNodes>
          <leafValues>0.2166065126657486 -0.3325093686580658</leafValues></_>
        <_>
          <internalNodes>0 -1 240 -0.056185282766819</internalNodes>
          <leafValues>0.30310651659965515 -0.21487902104854584</leafValues></_>
        <_>
          <internalNodes>0 -1 241 -0.003919793292880058</internalNodes>
          <leafValues>0.287471204996109 -0.21974694728851318</leafValues></_>
        <_>
          <internalNodes>0 -1 242 0.07430745661258698</internalNodes>
          <leafValues>-0.0994907021522522 0.5962267518043518</leafValues></_>
        <_>
          <internalNodes>0 -1 243 -0.025705864652991295</internalNodes>
          <leafValues>0.687772810459137 -0.08625360578298569</leafValues></_>
        <_>
          <internalNodes>0 -1 244 -0.03334425389766693</internalNodes>
          <leafValues>0.3850492537021637 -0.14744733273983002</leafValues></_>
        <_>
          <internalNodes>0 -1 245 -0.0026298342272639275</internalNodes>
          <leafValues>0.2799912691116333 -0.19720900058746338</leafValues></_>
        <_>
          <internalNodes>0 -1 246 -0.04804659262299538</internalNodes>
          <leafValues>-0.46414846181869507 0.11357562988996506</leafValues></_>
        <_>
          <internalNodes>0 -1 247 0.1774023175239563</internalNodes>
          <leafValues>0.07549181580543518 -0.7055491209030151</leafValues></_>
        <_>
          <internalNodes>0 -1 248 0.003456094302237034</internalNodes>
          <leafValues>0.07292642444372177 -0.6303927898406982</leafValues></_>
        <_>
          <internalNodes>0 -1 249 -0.01187574490904808</internalNodes>
          <leafValues>0.23405535519123077 -0.22188982367515564</leafValues></_>
        <_>
          <internalNodes>0 -1 250 0.014272709377110004</internalNodes>
          <leafValues>-0.25226926803588867 0.21207790076732635</leafValues></_>
        <_>
          <internalNodes>0 -1 251 -0.0032602439168840647</internalNodes>
          <leafValues>0.42027390003204346 -0.1454864889383316</leafValues></_>
        <_>
          <internalNodes>0 -1 252 -0.029067758470773697</internalNodes>
          <leafValues>0.514052152633667 -0.10005239397287369</leafValues></_>
        <_>
          <internalNodes>0 -1 253 -0.0008301986381411552</internalNodes>
          <leafValues>0.2796265780925751 -0.19759999215602875</leafValues></_>
        <_>
          <internalNodes>0 -1 254 -0.004861222580075264</internalNodes>
          <leafValues>0.27804845571517944 -0.1939641684293747</leafValues></_>
        <_>
          <internalNodes>0 -1 255 -0.00945502519607544</internalNodes>
          <leafValues>0.21374960243701935 -0.25218644738197327</leafValues></_>
        <_>
          <internalNodes>0 -1 256 0.06677523255348206</internalNodes>
          <leafValues>-0.1097012385725975 0.4312904179096222</leafValues></_>
        <_>
          <internalNodes>0 -1 257 -0.05149000883102417</internalNodes>
          <leafValues>0.5588256120681763 -0.0822119265794754</leafValues></_>
        <_>
          <internalNodes>0 -1 258 -0.06379428505897522</internalNodes>
          <leafValues>0.5998643040657043 -0.07428517937660217</leafValues></_>
        <_>
          <internalNodes>0 -1 259 -0.01717906817793846</internalNodes>
          <leafValues>-0.5895379781723022 0.08980458974838257</leafValues></_>
        <_>
          <internalNodes>0 -1 260 -0.0019083330407738686</internalNodes>
          <leafValues>0.168352872133255 -0.27812647819519043</leafValues></_>
        <_>
          <internalNodes>0 -1 261 -0.0038714264519512653</internalNodes>
          <leafValues>0.3425593376159668 -0.1599995344877243</leafValues></_>
        <_>
          <internalNodes>0 -1 262 0.021140186116099358</internalNodes>
          <leafValues>-0.11633726209402084 0.4495038092136383</leafValues></_>
        <_>
          <internalNodes>0 -1 248 -0.003913744818419218</internalNodes>
          <leafValues>-0.5365485548973083 0.1027861088514328</leafValues></_>
        <_>
          <internalNodes>0 -1 263 0.0024763522669672966</internalNodes>
          <leafValues>0.0585377998650074 -0.7742550373077393</leafValues></_>
        <_>
          <internalNodes>0 -1 264 -0.0021719117648899555</internalNodes>
          <leafValues>0.20750752091407776 -0.23232270777225494</leafValues></_>
        <_>
          <internalNodes>0 -1 265 -0.003440221305936575</internalNodes>
          <leafValues>-0.6785473823547363 0.06360962241888046</leafValues></_>
        <_>
          <internalNodes>0 -1 266 0.054063498973846436</internalNodes>
          <leafValues>0.054144587367773056 -0.6576425433158875</leafValues></_>
        <_>
          <internalNodes>0 -1 265 0.00175020145252347</internalNodes>
          <leafValues>0.07345545291900635 -0.5205413103103638</leafValues></_>
        <_>
          <internalNodes>0 -1 267 -0.21008454263210297</internalNodes>
          <leafValues>-0.6814438700675964 0.05800647661089897</leafValues></_>
        <_>
          <internalNodes>0 -1 268 0.008504170924425125</internalNodes>
          <leafValues>0.07098254561424255 -0.5573017001152039</leafValues></_>
        <_>
          <internalNodes>0 -1 269 -0.0008447967702522874</internalNodes>
          <leafValues>0.22098605334758759 -0.18273335695266724</leafValues></_>
        <_>
          <internalNodes>0 -1 270 -0.0032239099964499474</internalNodes>
          <leafValues>0.19559791684150696 -0.20469523966312408</leafValues></_>
        <_>
          <internalNodes>0 -1 271 -0.0025003235787153244</internalNodes>
          <leafValues>0.26893919706344604 -0.15157951414585114</leafValues></_>
        <_>
          <internalNodes>0 -1 272 -0.08269019424915314</internalNodes>
          <leafValues>-0.800089418888092 0.048039548099040985</leafValues></_>
        <_>
          <internalNodes>0 -1 273 -0.01901540532708168</internalNodes>
          <leafValues>0.34565603733062744 -0.12237457931041718</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 14 -->
    <_>
      <maxWeakCount>47</maxWeakCount>
      <stageThreshold>-1.8248504400253296</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 274 -0.021372519433498383</internalNodes>
          <leafValues>0.5999023914337158 -0.12356162816286087</leafValues></_>
        <_>
          <internalNodes>0 -1 275 0.031060487031936646</internalNodes>
          <leafValues>-0.5894757509231567 0.13473598659038544</leafValues></_>
        <_>
          <internalNodes>0 -1 276 0.013755900785326958</internalNodes>
          <leafValues>-0.1254521906375885 0.5889567136764526</leafValues></_>
        <_>
          <internalNodes>0 -1 277 -0.004387459717690945</internalNodes>
          <leafValues>0.2965170443058014 -0.21546146273612976</leafValues></_>
        <_>
          <internalNodes>0 -1 278 -0.02420242875814438</internalNodes>
          <leafValues>0.21513645350933075 -0.2962503433227539</leafValues></_>
        <_>
          <internalNodes>0 -1 279 -0.0041291615925729275</internalNodes>
          <leafValues>0.41578808426856995 -0.17097167670726776</leafValues></_>
        <_>
          <internalNodes>0 -1 280 0.0249907486140728</internalNodes>
          <leafValues>-0.2201921045780182 0.2748263478279114</leafValues></_>
        <_>
          <internalNodes>0 -1 281 -0.01152318250387907</internalNodes>
          <leafValues>0.3294009864330292 -0.21480359137058258</leafValues></_>
        <_>
          <internalNodes>0 -1 282 0.007857179269194603</internalNodes>
          <leafValues>-0.16060765087604523 0.3730004131793976</leafValues></_>
        <_>
          <internalNodes>0 -1 283 -0.004562057554721832</internalNodes>
          <leafValues>0.40345442295074463 -0.14921040832996368</leafValues></_>
        <_>
          <internalNodes>0 -1 284 0.06895779073238373</internalNodes>
          <leafValues>0.0964801013469696 -0.6485006809234619</leafValues></_>
        <_>
          <internalNodes>0 -1 285 -0.013162024319171906</internalNodes>
          <leafValues>0.25256261229515076 -0.23619909584522247</leafValues></_>
        <_>
          <internalNodes>0 -1 286 0.00597427599132061</internalNodes>
          <leafValues>-0.16013860702514648 0.3622871935367584</leafValues></_>
        <_>
          <internalNodes>0 -1 287 -0.002473264466971159</internalNodes>
          <leafValues>0.2094646692276001 -0.2774280607700348</leafValues></_>
        <_>
          <internalNodes>0 -1 288 -0.0005776612088084221</internalNodes>
          <leafValues>0.1745397299528122 -0.2991493046283722</leafValues></_>
        <_>
          <internalNodes>0 -1 289 0.02626153826713562</internalNodes>
          <leafValues>-0.1302412748336792 0.4432113468647003</leafValues></_>
        <_>
          <internalNodes>0 -1 290 -0.00455311918631196</internalNodes>
          <leafValues>0.2993699014186859 -0.1775399148464203</leafValues></_>
        <_>
          <internalNodes>0 -1 291 -0.0013991724699735641</internalNodes>
          <leafValues>0.31560763716697693 -0.15701285004615784</leafValues></_>
        <_>
          <internalNodes>0 -1 292 -0.004424575716257095</internalNodes>
          <leafValues>-0.7671436667442322 0.07343591749668121</leafValues></_>
        <_>
          <internalNodes>0 -1 293 0.022098209708929062</internalNodes>
          <leafValues>-0.16310274600982666 0.3224899470806122</leafValues></_>
        <_>
          <internalNodes>0 -1 294 0.06939001381397247</internalNodes>
          <leafValues>0.06284082680940628 -0.7966396808624268</leafValues></_>
        <_>
          <internalNodes>0 -1 295 0.0038056913763284683</internalNodes>
          <leafValues>0.047962404787540436 -0.7870252728462219</leafValues></_>
        <_>
          <internalNodes>0 -1 296 0.02573576755821705</internalNodes>
          <leafValues>-0.10819508135318756 0.43816620111465454</leafValues></_>
        <_>
          <internalNodes>0 -1 297 -0.004072941839694977</internalNodes>
          <leafValues>-0.5839084982872009 0.07709415256977081</leafValues></_>
        <_>
          <internalNodes>0 -1 298 -0.02207709290087223</internalNodes>
          <leafValues>0.5432929396629333 -0.07862842828035355</leafValues></_>
        <_>
          <internalNodes>0 -1 299 0.005972582846879959</internalNodes>
          <leafValues>-0.3045201897621155 0.15670159459114075</leafValues></_>
        <_>
          <internalNodes>0 -1 300 0.056364141404628754</internalNodes>
          <leafValues>0.07821940630674362 -0.5589533448219299</leafValues></_>
        <_>
          <internalNodes>0 -1 301 0.005746005102992058</internalNodes>
          <leafValues>-0.13820315897464752 0.31218278408050537</leafValues></_>
        <_>
          <internalNodes>0 -1 301 -0.00414765439927578</internalNodes>
          <leafValues>0.3654882311820984 -0.11438549309968948</leafValues></_>
        <_>
          <internalNodes>0 -1 302 -0.005797688849270344</internalNodes>
          <leafValues>0.1460421234369278 -0.2909065783023834</leafValues></_>
        <_>
          <internalNodes>0 -1 303 -0.000978337600827217</internalNodes>
          <leafValues>0.1507047712802887 -0.30545946955680847</leafValues></_>
        <_>
          <internalNodes>0 -1 304 0.007765119895339012</internalNodes>
          <leafValues>0.08047927916049957 -0.5385175347328186</leafValues></_>
        <_>
          <internalNodes>0 -1 305 -0.0365767702460289</internalNodes>
          <leafValues>0.22197836637496948 -0.19170382618904114</leafValues></_>
        <_>
          <internalNodes>0 -1 286 -0.00371612049639225</internalNodes>
          <leafValues>0.3449292480945587 -0.12070190906524658</leafValues></_>
        <_>
          <internalNodes>0 -1 306 -0.01393876038491726</internalNodes>
          <leafValues>0.1869073063135147 -0.22549064457416534</leafValues></_>
        <_>
          <internalNodes>0 -1 307 0.13570472598075867</internalNodes>
          <leafValues>0.056298885494470596 -0.7844728827476501</leafValues></_>
        <_>
          <internalNodes>0 -1 308 0.008243388496339321</internalNodes>
          <leafValues>-0.1282406449317932 0.3112475574016571</leafValues></_>
        <_>
          <internalNodes>0 -1 309 0.048777878284454346</internalNodes>
          <leafValues>-0.08369971066713333 0.46717411279678345</leafValues></_>
        <_>
          <internalNodes>0 -1 310 -0.0011684951605275273</internalNodes>
          <leafValues>-0.7020618319511414 0.05974064767360687</leafValues></_>
        <_>
          <internalNodes>0 -1 311 -0.016969161108136177</internalNodes>
          <leafValues>-0.5901753306388855 0.052941493690013885</leafValues></_>
        <_>
          <internalNodes>0 -1 310 0.0007662487914785743</internalNodes>
          <leafValues>0.06195767968893051 -0.5398812890052795</leafValues></_>
        <_>
          <internalNodes>0 -1 312 -0.14861923456192017</internalNodes>
          <leafValues>-0.736860454082489 0.04330796003341675</leafValues></_>
        <_>
          <internalNodes>0 -1 313 -0.1381201148033142</internalNodes>
          <leafValues>-0.48539453744888306 0.06688299030065536</leafValues></_>
        <_>
          <internalNodes>0 -1 314 0.021614208817481995</internalNodes>
          <leafValues>0.040335457772016525 -0.815626859664917</leafValues></_>
        <_>
          <internalNodes>0 -1 315 -0.0035466691479086876</internalNodes>
          <leafValues>0.1792152374982834 -0.20149746537208557</leafValues></_>
        <_>
          <internalNodes>0 -1 316 0.11822397261857986</internalNodes>
          <leafValues>0.07213856279850006 -0.4703611731529236</leafValues></_>
        <_>
          <internalNodes>0 -1 317 -0.001625285018235445</internalNodes>
          <leafValues>0.27662646770477295 -0.12091291695833206</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 15 -->
    <_>
      <maxWeakCount>52</maxWeakCount>
      <stageThreshold>-1.818739891052246</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 318 0.03478437289595604</internalNodes>
          <leafValues>-0.5564015507698059 0.14608868956565857</leafValues></_>
        <_>
          <internalNodes>0 -1 319 0.06248379871249199</internalNodes>
          <leafValues>-0.19236597418785095 0.45317310094833374</leafValues></_>
        <_>
          <internalNodes>0 -1 320 -0.03434621915221214</internalNodes>
          <leafValues>0.30440694093704224 -0.21056215465068817</leafValues></_>
        <_>
          <internalNodes>0 -1 321 -0.016653358936309814</internalNodes>
          <leafValues>0.5563896894454956 -0.10689280927181244</leafValues></_>
        <_>
          <internalNodes>0 -1 321 0.011694280430674553</internalNodes>
          <leafValues>-0.15675009787082672 0.4962082803249359</leafValues></_>
        <_>
          <internalNodes>0 -1 322 -0.0038772879634052515</internalNodes>
          <leafValues>0.2145489901304245 -0.26532241702079773</leafValues></_>
        <_>
          <internalNodes>0 -1 323 -0.030641980469226837</internalNodes>
          <leafValues>0.5080265998840332 -0.09983587265014648</leafValues></_>
        <_>
          <internalNodes>0 -1 324 0.013437900692224503</internalNodes>
          <leafValues>-0.10427170991897583 0.45917028188705444</leafValues></_>
        <_>
          <internalNodes>0 -1 325 -0.003868359373882413</internalNodes>
          <leafValues>-0.8115710616111755 0.06468362361192703</leafValues></_>
        <_>
          <internalNodes>0 -1 326 -0.0013416365254670382</internalNodes>
          <leafValues>0.28174304962158203 -0.17126411199569702</leafValues></_>
        <_>
          <internalNodes>0 -1 327 -0.004039372317492962</internalNodes>
          <leafValues>0.3681965470314026 -0.12790457904338837</leafValues></_>
        <_>
          <internalNodes>0 -1 328 -0.0029550516046583652</internalNodes>
          <leafValues>0.38213488459587097 -0.12041494250297546</leafValues></_>
        <_>
          <internalNodes>0 -1 328 0.003255570540204644</internalNodes>
          <leafValues>-0.1556786298751831 0.29561248421669006</leafValues></_>
        <_>
          <internalNodes>0 -1 329 0.05514838546514511</internalNodes>
          <leafValues>0.06136270985007286 -0.7898426055908203</leafValues></_>
        <_>
          <internalNodes>0 -1 330 -0.033979788422584534</internalNodes>
          <leafValues>-0.6657445430755615 0.055002037435770035</leafValues></_>
        <_>
          <internalNodes>0 -1 242 -0.05400387942790985</internalNodes>
          <leafValues>0.5363890528678894 -0.09377499669790268</leafValues></_>
        <_>
          <internalNodes>0 -1 331 -0.002953973365947604</internalNodes>
          <leafValues>0.1468268483877182 -0.3204224109649658</leafValues></_>
        <_>
          <internalNodes>0 -1 332 0.09826292097568512</internalNodes>
          <leafValues>0.0810915157198906 -0.5735697150230408</leafValues></_>
        <_>
          <internalNodes>0 -1 333 -0.002469379222020507</internalNodes>
          <leafValues>-0.6703693270683289 0.05810947343707085</leafValues></_>
        <_>
          <internalNodes>0 -1 334 0.0035077803768217564</internalNodes>
          <leafValues>-0.2017836719751358 0.21318843960762024</leafValues></_>
        <_>
          <internalNodes>0 -1 335 -0.0013959248317405581</internalNodes>
          <leafValues>0.328726202249527 -0.14661981165409088</leafValues></_>
        <_>
          <internalNodes>0 -1 336 -0.03011726588010788</internalNodes>
          <leafValues>0.2623167634010315 -0.19411145150661469</leafValues></_>
        <_>
          <internalNodes>0 -1 337 -0.0033663595095276833</internalNodes>
          <leafValues>0.3510502278804779 -0.14711934328079224</leafValues></_>
        <_>
          <internalNodes>0 -1 338 -0.015967436134815216</internalNodes>
          <leafValues>0.3144589364528656 -0.14892660081386566</leafValues></_>
        <_>
          <internalNodes>0 -1 325 0.0024297265335917473</internalNodes>
          <leafValues>0.08454864472150803 -0.522407054901123</leafValues></_>
        <_>
          <internalNodes>0 -1 339 -0.04006277024745941</internalNodes>
          <leafValues>0.31476062536239624 -0.13546061515808105</leafValues></_>
        <_>
          <internalNodes>0 -1 340 0.08855046331882477</internalNodes>
          <leafValues>0.054260313510894775 -0.8231659531593323</leafValues></_>
        <_>
          <internalNodes>0 -1 341 0.017135336995124817</internalNodes>
          <leafValues>-0.12499567866325378 0.36494413018226624</leafValues></_>
        <_>
          <internalNodes>0 -1 342 0.10865050554275513</internalNodes>
          <leafValues>0.07070495933294296 -0.5873709321022034</leafValues></_>
        <_>
          <internalNodes>0 -1 343 0.006936056073755026</internalNodes>
          <leafValues>-0.11380421370267868 0.35314732789993286</leafValues></_>
        <_>
          <internalNodes>0 -1 344 0.004188688471913338</internalNodes>
          <leafValues>0.056056827306747437 -0.7013982534408569</leafValues></_>
        <_>
          <internalNodes>0 -1 345 -0.014773357659578323</internalNodes>
          <leafValues>-0.49205780029296875 0.07057676464319229</leafValues></_>
        <_>
          <internalNodes>0 -1 346 -0.0029240192379802465</internalNodes>
          <leafValues>0.15181061625480652 -0.25068190693855286</leafValues></_>
        <_>
          <internalNodes>0 -1 347 -0.0259702168405056</internalNodes>
          <leafValues>0.5437144041061401 -0.07079960405826569</leafValues></_>
        <_>
          <internalNodes>0 -1 348 -0.014078732579946518</internalNodes>
          <leafValues>0.08427093178033829 -0.47455182671546936</leafValues></_>
        <_>
          <internalNodes>0 -1 349 -0.017627691850066185</internalNodes>
          <leafValues>0.2338232398033142 -0.16536317765712738</leafValues></_>
        <_>
          <internalNodes>0 -1 350 -0.0007637235103175044</internalNodes>
          <leafValues>0.17277871072292328 -0.2185640037059784</leafValues></_>
        <_>
          <internalNodes>0 -1 98 0.012504657730460167</internalNodes>
          <leafValues>-0.11221307516098022 0.39950498938560486</leafValues></_>
        <_>
          <internalNodes>0 -1 351 -0.022502809762954712</internalNodes>
          <leafValues>-0.6975582838058472 0.05521298944950104</leafValues></_>
        <_>
          <internalNodes>0 -1 352 -0.00289999321103096</internalNodes>
          <leafValues>0.1504094898700714 -0.23626179993152618</leafValues></_>
        <_>
          <internalNodes>0 -1 353 0.015383226796984673</internalNodes>
          <leafValues>-0.09010329097509384 0.4581478238105774</leafValues></_>
        <_>
          <internalNodes>0 -1 354 -0.0018757630605250597</internalNodes>
          <leafValues>0.19870255887508392 -0.20094384253025055</leafValues></_>
        <_>
          <internalNodes>0 -1 355 0.0030244027730077505</internalNodes>
          <leafValues>0.05874078720808029 -0.6348159313201904</leafValues></_>
        <_>
          <internalNodes>0 -1 356 -0.003944827243685722</internalNodes>
          <leafValues>0.30551233887672424 -0.12718316912651062</leafValues></_>
        <_>
          <internalNodes>0 -1 357 0.02261212468147278</internalNodes>
          <leafValues>0.08529642969369888 -0.48320472240448</leafValues></_>
        <_>
          <internalNodes>0 -1 358 -0.0011498865205794573</internalNodes>
          <leafValues>0.21108654141426086 -0.17041431367397308</leafValues></_>
        <_>
          <internalNodes>0 -1 359 0.01597660966217518</internalNodes>
          <leafValues>-0.20215927064418793 0.18095256388187408</leafValues></_>
        <_>
          <internalNodes>0 -1 360 -0.03494870662689209</internalNodes>
          <leafValues>0.5010660886764526 -0.07950878143310547</leafValues></_>
        <_>
          <internalNodes>0 -1 361 0.011181240901350975</internalNodes>
          <leafValues>0.07303832471370697 -0.511664628982544</leafValues></_>
        <_>
          <internalNodes>0 -1 362 0.004548071883618832</internalNodes>
          <leafValues>0.03934216871857643 -0.7633824348449707</leafValues></_>
        <_>
          <internalNodes>0 -1 363 -0.032425716519355774</internalNodes>
          <leafValues>-0.6499220728874207 0.047794315963983536</leafValues></_>
        <_>
          <internalNodes>0 -1 364 -0.0012646513059735298</internalNodes>
          <leafValues>0.21508248150348663 -0.17408724129199982</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 16 -->
    <_>
      <maxWeakCount>61</maxWeakCount>
      <stageThreshold>-1.8731104135513306</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 365 0.040170229971408844</internalNodes>
          <leafValues>-0.5534883737564087 0.12081218510866165</leafValues></_>
        <_>
          <internalNodes>0 -1 366 -0.021893037483096123</internalNodes>
          <leafValues>0.3068915903568268 -0.231359601020813</leafValues></_>
        <_>
          <internalNodes>0 -1 367 0.1520308405160904</internalNodes>
          <leafValues>0.0929807797074318 -0.6728465557098389</leafValues></_>
        <_>
          <internalNodes>0 -1 48 0.0386425219476223</internalNodes>
          <leafValues>-0.13265502452850342 0.4422198235988617</leafValues></_>
        <_>
          <internalNodes>0 -1 368 0.04798777028918266</internalNodes>
          <leafValues>-0.0942593589425087 0.5424842238426208</leafValues></_>
        <_>
          <internalNodes>0 -1 369 0.10062749683856964</internalNodes>
          <leafValues>-0.10625357180833817 0.4730425477027893</leafValues></_>
        <_>
          <internalNodes>0 -1 370 0.0034561248030513525</internalNodes>
          <leafValues>-0.2095194011926651 0.2677018642425537</leafValues></_>
        <_>
          <internalNodes>0 -1 371 0.016836892813444138</internalNodes>
          <leafValues>-0.0893649235367775 0.5819382071495056</leafValues></_>
        <_>
          <internalNodes>0 -1 372 0.1272892951965332</internalNodes>
          <leafValues>0.07546728104352951 -0.7588551044464111</leafValues></_>
        <_>
          <internalNodes>0 -1 373 -0.058397918939590454</internalNodes>
          <leafValues>0.2897354066371918 -0.17651857435703278</leafValues></_>
        <_>
          <internalNodes>0 -1 374 0.058997511863708496</internalNodes>
          <leafValues>0.07074612379074097 -0.7136085033416748</leafValues></_>
        <_>
          <internalNodes>0 -1 375 0.04547178000211716</internalNodes>
          <leafValues>-0.10247797518968582 0.5017051696777344</leafValues></_>
        <_>
          <internalNodes>0 -1 376 -0.01135588064789772</internalNodes>
          <leafValues>-0.6050813794136047 0.0774911642074585</leafValues></_>
        <_>
          <internalNodes>0 -1 377 0.0017947861924767494</internalNodes>
          <leafValues>-0.12294409424066544 0.3547743856906891</leafValues></_>
        <_>
          <internalNodes>0 -1 378 0.013099104166030884</internalNodes>
          <leafValues>-0.07227138429880142 0.5382246971130371</leafValues></_>
        <_>
          <internalNodes>0 -1 379 0.015212616883218288</internalNodes>
          <leafValues>-0.5358307957649231 0.08190517872571945</leafValues></_>
        <_>
          <internalNodes>0 -1 380 0.1745627522468567</internalNodes>
          <leafValues>0.048774395138025284 -0.7110608816146851</leafValues></_>
        <_>
          <internalNodes>0 -1 381 -0.002491900697350502</internalNodes>
          <leafValues>0.18386483192443848 -0.205191507935524</leafValues></_>
        <_>
          <internalNodes>0 -1 382 -0.0034609483554959297</internalNodes>
          <leafValues>-0.7933871150016785 0.04855279251933098</leafValues></_>
        <_>
          <internalNodes>0 -1 383 0.004605248104780912</internalNodes>
          <leafValues>-0.12703700363636017 0.3595850467681885</leafValues></_>
        <_>
          <internalNodes>0 -1 384 -0.00391381187364459</internalNodes>
          <leafValues>0.35652709007263184 -0.14897288382053375</leafValues></_>
        <_>
          <internalNodes>0 -1 385 0.011008240282535553</internalNodes>
          <leafValues>-0.17051959037780762 0.229063481092453</leafValues></_>
        <_>
          <internalNodes>0 -1 386 0.044250279664993286</internalNodes>
          <leafValues>0.10643482953310013 -0.5168012380599976</leafValues></_>
        <_>
          <internalNodes>0 -1 387 -0.003612314350903034</internalNodes>
          <leafValues>0.27201467752456665 -0.14500688016414642</leafValues></_>
        <_>
          <internalNodes>0 -1 388 -0.002115690615028143</internalNodes>
          <leafValues>0.19053956866264343 -0.19304662942886353</leafValues></_>
        <_>
          <internalNodes>0 -1 389 0.0860598236322403</internalNodes>
          <leafValues>0.06513326615095139 -0.5372149348258972</leafValues></_>
        <_>
          <internalNodes>0 -1 390 -0.01805431768298149</internalNodes>
          <leafValues>0.23382773995399475 -0.15191639959812164</leafValues></_>
        <_>
          <internalNodes>0 -1 391 0.015425496734678745</internalNodes>
          <leafValues>-0.08558599650859833 0.4148911237716675</leafValues></_>
        <_>
          <internalNodes>0 -1 392 0.034581370651721954</internalNodes>
          <leafValues>-0.06841752678155899 0.5135578513145447</leafValues></_>
        <_>
          <internalNodes>0 -1 393 0.009608371183276176</internalNodes>
          <leafValues>-0.15062057971954346 0.24296730756759644</leafValues></_>
        <_>
          <internalNodes>0 -1 394 -0.07571190595626831</internalNodes>
          <leafValues>0.14292922616004944 -0.2520976960659027</leafValues></_>
        <_>
          <internalNodes>0 -1 395 -0.006028189789503813</internalNodes>
          <leafValues>0.39692285656929016 -0.08818556368350983</leafValues></_>
        <_>
          <internalNodes>0 -1 396 -0.0028417552821338177</internalNodes>
          <leafValues>0.3110651671886444 -0.12531189620494843</leafValues></_>
        <_>
          <internalNodes>0 -1 397 0.009447423741221428</internalNodes>
          <leafValues>0.06560765951871872 -0.5165952444076538</leafValues></_>
        <_>
          <internalNodes>0 -1 398 -0.0016709601040929556</internalNodes>
          <leafValues>0.13128265738487244 -0.26384881138801575</leafValues></_>
        <_>
          <internalNodes>0 -1 399 -0.0024844161234796047</internalNodes>
          <leafValues>0.3029714822769165 -0.10777711868286133</leafValues></_>
        <_>
          <internalNodes>0 -1 400 -0.004668218549340963</internalNodes>
          <leafValues>-0.7349637150764465 0.04543048143386841</leafValues></_>
        <_>
          <internalNodes>0 -1 401 -0.005750770680606365</internalNodes>
          <leafValues>0.3379545509815216 -0.10576081275939941</leafValues></_>
        <_>
          <internalNodes>0 -1 402 -0.00970117561519146</internalNodes>
          <leafValues>0.1995936632156372 -0.16748371720314026</leafValues></_>
        <_>
          <internalNodes>0 -1 403 -0.0018398698884993792</internalNodes>
          <leafValues>0.2680685222148895 -0.14796578884124756</leafValues></_>
        <_>
          <internalNodes>0 -1 404 -0.005540986079722643</internalNodes>
          <leafValues>-0.6683585047721863 0.05550986900925636</leafValues></_>
        <_>
          <internalNodes>0 -1 405 0.00924639217555523</internalNodes>
          <leafValues>-0.0889076218008995 0.4861927032470703</leafValues></_>
        <_>
          <internalNodes>0 -1 406 -0.10120515525341034</internalNodes>
          <leafValues>0.425229549407959 -0.07572276145219803</leafValues></_>
        <_>
          <internalNodes>0 -1 407 -0.14291539788246155</internalNodes>
          <leafValues>-0.6760987043380737 0.055396538227796555</leafValues></_>
        <_>
          <internalNodes>0 -1 408 0.022471629083156586</internalNodes>
          <leafValues>-0.23667012155056 0.15499331057071686</leafValues></_>
        <_>
          <internalNodes>0 -1 400 0.0033434447832405567</internalNodes>
          <leafValues>0.05167834833264351 -0.6383838653564453</leafValues></_>
        <_>
          <internalNodes>0 -1 409 0.1226319819688797</internalNodes>
          <leafValues>0.03967326134443283 -0.6763144731521606</leafValues></_>
        <_>
          <internalNodes>0 -1 410 0.00801919586956501</internalNodes>
          <leafValues>-0.1305026412010193 0.2710983157157898</leafValues></_>
        <_>
          <internalNodes>0 -1 411 -0.003073868341743946</internalNodes>
          <leafValues>-0.705639660358429 0.04759535193443298</leafValues></_>
        <_>
          <internalNodes>0 -1 412 -0.016701767221093178</internalNodes>
          <leafValues>0.29324057698249817 -0.10983408987522125</leafValues></_>
        <_>
          <internalNodes>0 -1 413 -0.054938457906246185</internalNodes>
          <leafValues>-0.5743098855018616 0.0636625736951828</leafValues></_>
        <_>
          <internalNodes>0 -1 414 -0.004099154844880104</internalNodes>
          <leafValues>0.18206703662872314 -0.19208882749080658</leafValues></_>
        <_>
          <internalNodes>0 -1 415 -0.0033655166625976562</internalNodes>
          <leafValues>-0.7396484613418579 0.04329743608832359</leafValues></_>
        <_>
          <internalNodes>0 -1 416 0.010853836312890053</internalNodes>
          <leafValues>0.1091831773519516 -0.2839696705341339</leafValues></_>
        <_>
          <internalNodes>0 -1 417 -0.030768807977437973</internalNodes>
          <leafValues>0.5213103890419006 -0.06552645564079285</leafValues></_>
        <_>
          <internalNodes>0 -1 418 0.016622012481093407</internalNodes>
          <leafValues>-0.04745471850037575 0.6012413501739502</leafValues></_>
        <_>
          <internalNodes>0 -1 419 -0.0036828257143497467</internalNodes>
          <leafValues>0.20461076498031616 -0.15457507967948914</leafValues></_>
        <_>
          <internalNodes>0 -1 420 -0.0024503287859261036</internalNodes>
          <leafValues>0.19034215807914734 -0.22791939973831177</leafValues></_>
        <_>
          <internalNodes>0 -1 421 0.0009709744481369853</internalNodes>
          <leafValues>-0.12310761213302612 0.2941717505455017</leafValues></_>
        <_>
          <internalNodes>0 -1 91 -0.016902204602956772</internalNodes>
          <leafValues>0.29772624373435974 -0.11356445401906967</leafValues></_>
        <_>
          <internalNodes>0 -1 417 0.01644809916615486</internalNodes>
          <leafValues>-0.16283850371837616 0.21480943262577057</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 17 -->
    <_>
      <maxWeakCount>54</maxWeakCount>
      <stageThreshold>-1.6493959426879883</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 422 0.04719915986061096</internalNodes>
          <leafValues>-0.4541863203048706 0.16009369492530823</leafValues></_>
        <_>
          <internalNodes>0 -1 423 0.06856724619865417</internalNodes>
          <leafValues>-0.5469308495521545 0.0985783040523529</leafValues></_>
        <_>
          <internalNodes>0 -1 424 0.027513258159160614</internalNodes>
          <leafValues>-0.1101837307214737 0.5472316741943359</leafValues></_>
        <_>
          <internalNodes>0 -1 425 0.027868768200278282</internalNodes>
          <leafValues>-0.11227335780858994 0.4389808177947998</leafValues></_>
        <_>
          <internalNodes>0 -1 426 -0.013920189812779427</internalNodes>
          <leafValues>0.24076129496097565 -0.20608365535736084</leafValues></_>
        <_>
          <internalNodes>0 -1 427 -0.0017474887426942587</internalNodes>
          <leafValues>0.1673029661178589 -0.30628904700279236</leafValues></_>
        <_>
          <internalNodes>0 -1 428 -0.05065372958779335</internalNodes>
          <leafValues>0.46256622672080994 -0.11905284970998764</leafValues></_>
        <_>
          <internalNodes>0 -1 429 0.1615583449602127</internalNodes>
          <leafValues>0.07526741921901703 -0.6948580145835876</leafValues></_>
        <_>
          <internalNodes>0 -1 430 0.014317014254629612</internalNodes>
          <leafValues>-0.13234467804431915 0.3764527142047882</leafValues></_>
        <_>
          <internalNodes>0 -1 431 -0.005450044292956591</internalNodes>
          <leafValues>0.2199716866016388 -0.23170658946037292</leafValues></_>
        <_>
          <internalNodes>0 -1 432 0.043217651546001434</internalNodes>
          <leafValues>-0.12146347761154175 0.4103398621082306</leafValues></_>
        <_>
          <internalNodes>0 -1 430 -0.006856507621705532</internalNodes>
          <leafValues>0.43884924054145813 -0.09615997225046158</leafValues></_>
        <_>
          <internalNodes>0 -1 433 -0.04147742688655853</internalNodes>
          <leafValues>0.33594855666160583 -0.12571921944618225</leafValues></_>
        <_>
          <internalNodes>0 -1 434 -0.01799192652106285</internalNodes>
          <leafValues>0.30915582180023193 -0.16153813898563385</leafValues></_>
        <_>
          <internalNodes>0 -1 435 0.12356039881706238</internalNodes>
          <leafValues>0.06465203315019608 -0.670349657535553</leafValues></_>
        <_>
          <internalNodes>0 -1 436 -0.05681871622800827</internalNodes>
          <leafValues>-0.4479096233844757 0.10143271088600159</leafValues></_>
        <_>
          <internalNodes>0 -1 437 -0.0022326158359646797</internalNodes>
          <leafValues>0.23794403672218323 -0.17422644793987274</leafValues></_>
        <_>
          <internalNodes>0 -1 438 -0.013469980098307133</internalNodes>
          <leafValues>-0.6101066470146179 0.06839030981063843</leafValues></_>
        <_>
          <internalNodes>0 -1 439 0.022484060376882553</internalNodes>
          <leafValues>-0.14651548862457275 0.28686484694480896</leafValues></_>
        <_>
          <internalNodes>0 -1 440 0.0010593377519398928</internalNodes>
          <leafValues>-0.13385434448719025 0.30539780855178833</leafValues></_>
        <_>
          <internalNodes>0 -1 441 0.0055826809257268906</internalNodes>
          <leafValues>-0.16743746399879456 0.27494877576828003</leafValues></_>
        <_>
          <internalNodes>0 -1 442 0.012333572842180729</internalNodes>
          <leafValues>0.0631268322467804 -0.7066932916641235</leafValues></_>
        <_>
          <internalNodes>0 -1 443 0.03797066584229469</internalNodes>
          <leafValues>0.0507972277700901 -0.6683682799339294</leafValues></_>
        <_>
          <internalNodes>0 -1 444 0.0017596979159861803</internalNodes>
          <leafValues>0.055685799568891525 -0.6018905639648438</leafValues></_>
        <_>
          <internalNodes>0 -1 445 -0.0036264476366341114</internalNodes>
          <leafValues>-0.5947288274765015 0.05719074606895447</leafValues></_>
        <_>
          <internalNodes>0 -1 446 -0.017399420961737633</internalNodes>
          <leafValues>-0.5679690837860107 0.05849204957485199</leafValues></_>
        <_>
          <internalNodes>0 -1 447 -0.0019671660847961903</internalNodes>
          <leafValues>0.30696606636047363 -0.1215229332447052</leafValues></_>
        <_>
          <internalNodes>0 -1 448 0.06539709866046906</internalNodes>
          <leafValues>0.05388088896870613 -0.7165837287902832</leafValues></_>
        <_>
          <internalNodes>0 -1 449 0.006895514205098152</internalNodes>
          <leafValues>-0.4626542031764984 0.07830150425434113</leafValues></_>
        <_>
          <internalNodes>0 -1 450 -0.0063384659588336945</internalNodes>
          <leafValues>-0.8191119432449341 0.036909885704517365</leafValues></_>
        <_>
          <internalNodes>0 -1 451 0.0049538277089595795</internalNodes>
          <leafValues>-0.12835633754730225 0.2867734134197235</leafValues></_>
        <_>
          <internalNodes>0 -1 452 -0.0024137008003890514</internalNodes>
          <leafValues>0.2326570451259613 -0.15772809088230133</leafValues></_>
        <_>
          <internalNodes>0 -1 453 0.027718666940927505</internalNodes>
          <leafValues>0.09070737659931183 -0.4438812732696533</leafValues></_>
        <_>
          <internalNodes>0 -1 454 -0.003383033210411668</internalNodes>
          <leafValues>0.24701888859272003 -0.14884330332279205</leafValues></_>
        <_>
          <internalNodes>0 -1 455 0.04366409033536911</internalNodes>
          <leafValues>0.07964220643043518 -0.5289489030838013</leafValues></_>
        <_>
          <internalNodes>0 -1 456 0.0931328758597374</internalNodes>
          <leafValues>0.049158599227666855 -0.6404009461402893</leafValues></_>
        <_>
          <internalNodes>0 -1 457 -0.014370636083185673</internalNodes>
          <leafValues>0.6163681745529175 -0.06924523413181305</leafValues></_>
        <_>
          <internalNodes>0 -1 458 0.014720723032951355</internalNodes>
          <leafValues>-0.21516597270965576 0.1946810930967331</leafValues></_>
        <_>
          <internalNodes>0 -1 459 0.03679762780666351</internalNodes>
          <leafValues>-0.054643284529447556 0.6613253355026245</leafValues></_>
        <_>
          <internalNodes>0 -1 460 -0.08844177424907684</internalNodes>
          <leafValues>0.237401083111763 -0.15470311045646667</leafValues></_>
        <_>
          <internalNodes>0 -1 461 -0.0018794335192069411</internalNodes>
          <leafValues>0.19863945245742798 -0.22402846813201904</leafValues></_>
        <_>
          <internalNodes>0 -1 462 -0.07334090769290924</internalNodes>
          <leafValues>-0.8472017645835876 0.0454951748251915</leafValues></_>
        <_>
          <internalNodes>0 -1 463 -0.049948498606681824</internalNodes>
          <leafValues>-0.5115189552307129 0.05182088911533356</leafValues></_>
        <_>
          <internalNodes>0 -1 464 -0.022120587527751923</internalNodes>
          <leafValues>0.5726372599601746 -0.06037401035428047</leafValues></_>
        <_>
          <internalNodes>0 -1 465 0.0041925739496946335</internalNodes>
          <leafValues>-0.1581094115972519 0.2571565806865692</leafValues></_>
        <_>
          <internalNodes>0 -1 466 0.006003094837069511</internalNodes>
          <leafValues>0.04604070261120796 -0.73917156457901</leafValues></_>
        <_>
          <internalNodes>0 -1 467 -0.02196895331144333</internalNodes>
          <leafValues>0.4393919110298157 -0.081020288169384</leafValues></_>
        <_>
          <internalNodes>0 -1 468 0.00876089371740818</internalNodes>
          <leafValues>-0.06917235255241394 0.4513190984725952</leafValues></_>
        <_>
          <internalNodes>0 -1 469 -0.0071651516482234</internalNodes>
          <leafValues>0.06414126604795456 -0.5463583469390869</leafValues></_>
        <_>
          <internalNodes>0 -1 470 5.30953511770349e-05</internalNodes>
          <leafValues>-0.15066097676753998 0.20467138290405273</leafValues></_>
        <_>
          <internalNodes>0 -1 471 0.01468903198838234</internalNodes>
          <leafValues>-0.059734243899583817 0.5121262073516846</leafValues></_>
        <_>
          <internalNodes>0 -1 472 -0.0035322890616953373</internalNodes>
          <leafValues>0.15008004009723663 -0.20511025190353394</leafValues></_>
        <_>
          <internalNodes>0 -1 473 -0.15206778049468994</internalNodes>
          <leafValues>-0.501720130443573 0.06108267605304718</leafValues></_>
        <_>
          <internalNodes>0 -1 474 -0.006324976682662964</internalNodes>
          <leafValues>-0.6323527693748474 0.04368916526436806</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 18 -->
    <_>
      <maxWeakCount>57</maxWeakCount>
      <stageThreshold>-1.7284142971038818</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 475 0.06331199407577515</internalNodes>
          <leafValues>-0.6506486535072327 0.12026519328355789</leafValues></_>
        <_>
          <internalNodes>0 -1 476 -0.016730695962905884</internalNodes>
          <leafValues>0.3127865195274353 -0.22444584965705872</leafValues></_>
        <_>
          <internalNodes>0 -1 477 0.07128351926803589</internalNodes>
          <leafValues>-0.1132938340306282 0.4747987389564514</leafValues></_>
        <_>
          <internalNodes>0 -1 478 0.0774354338645935</internalNodes>
          <leafValues>-0.10133597999811172 0.5453903675079346</leafValues></_>
        <_>
          <internalNodes>0 -1 479 -0.023303240537643433</internalNodes>
          <leafValues>0.20082275569438934 -0.2973642349243164</leafValues></_>
        <_>
          <internalNodes>0 -1 480 -0.012288324534893036</internalNodes>
          <leafValues>0.29786255955696106 -0.18147024512290955</leafValues></_>
        <_>
          <internalNodes>0 -1 481 -0.0012590347323566675</internalNodes>
          <leafValues>0.3185120224952698 -0.18646137416362762</leafValues></_>
        <_>
          <internalNodes>0 -1 482 0.003801933955401182</internalNodes>
          <leafValues>-0.4572644829750061 0.12579967081546783</leafValues></_>
        <_>
          <internalNodes>0 -1 483 -0.0284525565803051</internalNodes>
          <leafValues>0.37308987975120544 -0.1337996870279312</leafValues></_>
        <_>
          <internalNodes>0 -1 484 -0.005848234985023737</internalNodes>
          <leafValues>-0.7499672174453735 0.06923853605985641</leafValues></_>
        <_>
          <internalNodes>0 -1 485 0.019034089520573616</internalNodes>
          <leafValues>-0.08907665312290192 0.626376211643219</leafValues></_>
        <_>
          <internalNodes>0 -1 486 0.0022179156076163054</internalNodes>
          <leafValues>-0.12593673169612885 0.3856906294822693</leafValues></_>
        <_>
          <internalNodes>0 -1 487 -0.0176802147179842</internalNodes>
          <leafValues>0.26487645506858826 -0.1900915950536728</leafValues></_>
        <_>
          <internalNodes>0 -1 191 -0.00789843313395977</internalNodes>
          <leafValues>0.6020656228065491 -0.0865485817193985</leafValues></_>
        <_>
          <internalNodes>0 -1 488 -0.023285362869501114</internalNodes>
          <leafValues>0.1933969110250473 -0.3404954969882965</leafValues></_>
        <_>
          <internalNodes>0 -1 489 -0.009876077063381672</internalNodes>
          <leafValues>0.2177097648382187 -0.2625413239002228</leafValues></_>
        <_>
          <internalNodes>0 -1 490 0.007284796796739101</internalNodes>
          <leafValues>0.08264138549566269 -0.5546708703041077</leafValues></_>
        <_>
          <internalNodes>0 -1 491 0.1057073175907135</internalNodes>
          <leafValues>0.07561653107404709 -0.5562363266944885</leafValues></_>
        <_>
          <internalNodes>0 -1 492 -0.1982411891222</internalNodes>
          <leafValues>-0.463226318359375 0.09863235056400299</leafValues></_>
        <_>
          <internalNodes>0 -1 493 -0.005637376569211483</internalNodes>
          <leafValues>-0.750755250453949 0.05485329404473305</leafValues></_>
        <_>
          <internalNodes>0 -1 494 -0.0008607429917901754</internalNodes>
          <leafValues>0.1188046857714653 -0.33199769258499146</leafValues></_>
        <_>
          <internalNodes>0 -1 494 -0.018336012959480286</internalNodes>
          <leafValues>-0.6441096663475037 0.06063602864742279</leafValues></_>
        <_>
          <internalNodes>0 -1 495 0.03494219854474068</internalNodes>
          <leafValues>-0.09378572553396225 0.5116372108459473</leafValues></_>
        <_>
          <internalNodes>0 -1 496 0.005003579892218113</internalNodes>
          <leafValues>-0.12606368958950043 0.3392162024974823</leafValues></_>
        <_>
          <internalNodes>0 -1 497 -0.05302610620856285</internalNodes>
          <leafValues>-0.6582211256027222 0.07287172973155975</leafValues></_>
        <_>
          <internalNodes>0 -1 498 -0.002409306587651372</internalNodes>
          <leafValues>0.2317132204771042 -0.17464397847652435</leafValues></_>
        <_>
          <internalNodes>0 -1 499 -0.01204831711947918</internalNodes>
          <leafValues>0.4503743052482605 -0.08777561038732529</leafValues></_>
        <_>
          <internalNodes>0 -1 500 -0.15073558688163757</internalNodes>
          <leafValues>0.48032137751579285 -0.07841651886701584</leafValues></_>
        <_>
          <internalNodes>0 -1 501 0.009312737733125687</internalNodes>
          <leafValues>-0.277963787317276 0.13942405581474304</leafValues></_>
        <_>
          <internalNodes>0 -1 502 0.03592634201049805</internalNodes>
          <leafValues>-0.12024594098329544 0.36367401480674744</leafValues></_>
        <_>
          <internalNodes>0 -1 503 -0.025629766285419464</internalNodes>
          <leafValues>0.5506643652915955 -0.07003132998943329</leafValues></_>
        <_>
          <internalNodes>0 -1 504 0.017602792009711266</internalNodes>
          <leafValues>-0.19203343987464905 0.2455701231956482</leafValues></_>
        <_>
          <internalNodes>0 -1 505 -0.005192114040255547</internalNodes>
          <leafValues>0.23834161460399628 -0.1657099574804306</leafValues></_>
        <_>
          <internalNodes>0 -1 506 0.06504268944263458</internalNodes>
          <leafValues>0.05380704626441002 -0.6916065812110901</leafValues></_>
        <_>
          <internalNodes>0 -1 507 -0.0027907676994800568</internalNodes>
          <leafValues>-0.6708939671516418 0.049223143607378006</leafValues></_>
        <_>
          <internalNodes>0 -1 508 -0.08484043180942535</internalNodes>
          <leafValues>-0.5998488068580627 0.055255066603422165</leafValues></_>
        <_>
          <internalNodes>0 -1 509 -0.03812411427497864</internalNodes>
          <leafValues>0.6316750049591064 -0.061906907707452774</leafValues></_>
        <_>
          <internalNodes>0 -1 510 -0.006295045837759972</internalNodes>
          <leafValues>0.3491267263889313 -0.10204697400331497</leafValues></_>
        <_>
          <internalNodes>0 -1 511 -0.10409953445196152</internalNodes>
          <leafValues>-0.824210524559021 0.04524374008178711</leafValues></_>
        <_>
          <internalNodes>0 -1 512 0.00770881213247776</internalNodes>
          <leafValues>-0.48301076889038086 0.06469029933214188</leafValues></_>
        <_>
          <internalNodes>0 -1 513 -0.0020314818248152733</internalNodes>
          <leafValues>0.2750357687473297 -0.13004672527313232</leafValues></_>
        <_>
          <internalNodes>0 -1 514 0.014123957604169846</internalNodes>
          <leafValues>0.05849480628967285 -0.6644936800003052</leafValues></_>
        <_>
          <internalNodes>0 -1 478 -0.06124699115753174</internalNodes>
          <leafValues>0.6017426252365112 -0.06839146465063095</leafValues></_>
        <_>
          <internalNodes>0 -1 515 0.004076387733221054</internalNodes>
          <leafValues>0.09833893179893494 -0.40018731355667114</leafValues></_>
        <_>
          <internalNodes>0 -1 516 0.005384309217333794</internalNodes>
          <leafValues>0.18207840621471405 -0.21070340275764465</leafValues></_>
        <_>
          <internalNodes>0 -1 517 -0.005536707118153572</internalNodes>
          <leafValues>0.321880042552948 -0.12332196533679962</leafValues></_>
        <_>
          <internalNodes>0 -1 518 -0.024888338521122932</internalNodes>
          <leafValues>-0.46237912774086 0.09440367668867111</leafValues></_>
        <_>
          <internalNodes>0 -1 519 -0.003159802407026291</internalNodes>
          <leafValues>-0.609995424747467 0.054870836436748505</leafValues></_>
        <_>
          <internalNodes>0 -1 519 0.0018230996793136</internalNodes>
          <leafValues>0.0791042372584343 -0.39772829413414</leafValues></_>
        <_>
          <internalNodes>0 -1 520 0.02086091786623001</internalNodes>
          <leafValues>-0.07557316869497299 0.4482291042804718</leafValues></_>
        <_>
          <internalNodes>0 -1 191 0.009447520598769188</internalNodes>
          <leafValues>-0.0709829330444336 0.45380836725234985</leafValues></_>
        <_>
          <internalNodes>0 -1 521 -0.08325400948524475</internalNodes>
          <leafValues>0.2715930938720703 -0.12991191446781158</leafValues></_>
        <_>
          <internalNodes>0 -1 522 0.01295799296349287</internalNodes>
          <leafValues>-0.054730333387851715 0.6411042213439941</leafValues></_>
        <_>
          <internalNodes>0 -1 523 -0.0006641587824560702</internalNodes>
          <leafValues>0.2107943296432495 -0.16523946821689606</leafValues></_>
        <_>
          <internalNodes>0 -1 524 0.005069707054644823</internalNodes>
          <leafValues>-0.12892024219036102 0.2864542007446289</leafValues></_>
        <_>
          <internalNodes>0 -1 525 -0.004572422243654728</internalNodes>
          <leafValues>0.5482110977172852 -0.06861021369695663</leafValues></_>
        <_>
          <internalNodes>0 -1 526 0.005308301653712988</internalNodes>
          <leafValues>-0.10590391606092453 0.3325170874595642</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 19 -->
    <_>
      <maxWeakCount>53</maxWeakCount>
      <stageThreshold>-1.6394261121749878</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 527 0.004957851953804493</internalNodes>
          <leafValues>-0.4686920940876007 0.1557183414697647</leafValues></_>
        <_>
          <internalNodes>0 -1 528 -0.0022526856046169996</internalNodes>
          <leafValues>0.2628267705440521 -0.27393338084220886</leafValues></_>
        <_>
          <internalNodes>0 -1 274 -0.023305479437112808</internalNodes>
          <leafValues>0.6041020750999451 -0.10978879034519196</leafValues></_>
        <_>
          <internalNodes>0 -1 529 0.015123158693313599</internalNodes>
          <leafValues>-0.09609057754278183 0.5734636783599854</leafValues></_>
        <_>
          <internalNodes>0 -1 530 0.0006080809980630875</internalNodes>
          <leafValues>-0.12311232835054398 0.40504518151283264</leafValues></_>
        <_>
          <internalNodes>0 -1 531 0.025049597024917603</internalNodes>
          <leafValues>0.12268343567848206 -0.44110187888145447</leafValues></_>
        <_>
          <internalNodes>0 -1 532 0.007936336100101471</internalNodes>
          <leafValues>-0.0920746922492981 0.6053857803344727</leafValues></_>
        <_>
          <internalNodes>0 -1 533 -0.022129982709884644</internalNodes>
          <leafValues>0.2097930759191513 -0.3545041084289551</leafValues></_>
        <_>
          <internalNodes>0 -1 534 -0.02921760268509388</internalNodes>
          <leafValues>0.2306169867515564 -0.24739255011081696</leafValues></_>
        <_>
          <internalNodes>0 -1 535 -0.002181371208280325</internalNodes>
          <leafValues>0.18729327619075775 -0.30424758791923523</leafValues></_>
        <_>
          <internalNodes>0 -1 536 -0.15103042125701904</internalNodes>
          <leafValues>-0.6323831081390381 0.07799840718507767</leafValues></_>
        <_>
          <internalNodes>0 -1 537 0.0015530296368524432</internalNodes>
          <leafValues>0.0855293944478035 -0.5208799839019775</leafValues></_>
        <_>
          <internalNodes>0 -1 538 0.06447723507881165</internalNodes>
          <leafValues>0.06376602500677109 -0.7097256779670715</leafValues></_>
        <_>
          <internalNodes>0 -1 539 0.019998054951429367</internalNodes>
          <leafValues>-0.31128302216529846 0.15958991646766663</leafValues></_>
        <_>
          <internalNodes>0 -1 540 -0.014576110057532787</internalNodes>
          <leafValues>0.5234156847000122 -0.10539397597312927</leafValues></_>
        <_>
          <internalNodes>0 -1 541 0.004659305326640606</internalNodes>
          <leafValues>0.25295379757881165 -0.2218816578388214</leafValues></_>
        <_>
          <internalNodes>0 -1 542 0.17534619569778442</internalNodes>
          <leafValues>0.06922654807567596 -0.7339444160461426</leafValues></_>
        <_>
          <internalNodes>0 -1 543 -0.0005911302287131548</internalNodes>
          <leafValues>0.12259504199028015 -0.3776901364326477</leafValues></_>
        <_>
          <internalNodes>0 -1 544 -0.028634732589125633</internalNodes>
          <leafValues>0.26929038763046265 -0.16872693598270416</leafValues></_>
        <_>
          <internalNodes>0 -1 545 -0.0034610768780112267</internalNodes>
          <leafValues>0.3828408122062683 -0.1386968344449997</leafValues></_>
        <_>
          <internalNodes>0 -1 546 0.05785854905843735</internalNodes>
          <leafValues>0.07550959289073944 -0.8125771284103394</leafValues></_>
        <_>
          <internalNodes>0 -1 547 -0.003208675654605031</internalNodes>
          <leafValues>0.24520766735076904 -0.19717319309711456</leafValues></_>
        <_>
          <internalNodes>0 -1 548 0.019898373633623123</internalNodes>
          <leafValues>-0.07056808471679688 0.7066357135772705</leafValues></_>
        <_>
          <internalNodes>0 -1 549 -0.00021269310673233122</internalNodes>
          <leafValues>0.2561888098716736 -0.18348900973796844</leafValues></_>
        <_>
          <internalNodes>0 -1 550 0.0447746217250824</internalNodes>
          <leafValues>0.08300671726465225 -0.4893398582935333</leafValues></_>
        <_>
          <internalNodes>0 -1 551 -0.008918398059904575</internalNodes>
          <leafValues>0.4610311985015869 -0.10526461154222488</leafValues></_>
        <_>
          <internalNodes>0 -1 552 -0.018717149272561073</internalNodes>
          <leafValues>-0.6823055148124695 0.06986803561449051</leafValues></_>
        <_>
          <internalNodes>0 -1 553 -0.0036264671944081783</internalNodes>
          <leafValues>0.4204433262348175 -0.11142466962337494</leafValues></_>
        <_>
          <internalNodes>0 -1 554 0.02530898153781891</internalNodes>
          <leafValues>0.12390206754207611 -0.417220801115036</leafValues></_>
        <_>
          <internalNodes>0 -1 555 -0.011850444599986076</internalNodes>
          <leafValues>0.12073533982038498 -0.3600544333457947</leafValues></_>
        <_>
          <internalNodes>0 -1 556 -0.09278684854507446</internalNodes>
          <leafValues>-0.6563078165054321 0.06677194684743881</leafValues></_>
        <_>
          <internalNodes>0 -1 557 -0.004852862097322941</internalNodes>
          <leafValues>0.3491334021091461 -0.13376687467098236</leafValues></_>
        <_>
          <internalNodes>0 -1 558 -0.009297816082835197</internalNodes>
          <leafValues>-0.5827670097351074 0.07335294783115387</leafValues></_>
        <_>
          <internalNodes>0 -1 559 -0.004023669753223658</internalNodes>
          <leafValues>0.2284046709537506 -0.18009673058986664</leafValues></_>
        <_>
          <internalNodes>0 -1 560 0.03138963133096695</internalNodes>
          <leafValues>-0.15486454963684082 0.26176050305366516</leafValues></_>
        <_>
          <internalNodes>0 -1 561 -0.0024727180134505033</internalNodes>
          <leafValues>0.33137208223342896 -0.1309078335762024</leafValues></_>
        <_>
          <internalNodes>0 -1 562 -0.024338018149137497</internalNodes>
          <leafValues>0.21525168418884277 -0.23794636130332947</leafValues></_>
        <_>
          <internalNodes>0 -1 563 0.020026259124279022</internalNodes>
          <leafValues>-0.14754486083984375 0.27663692831993103</leafValues></_>
        <_>
          <internalNodes>0 -1 564 -0.003200890962034464</internalNodes>
          <leafValues>-0.7742665410041809 0.0479862280189991</leafValues></_>
        <_>
          <internalNodes>0 -1 565 0.009016097523272038</internalNodes>
          <leafValues>-0.11193600296974182 0.3360886573791504</leafValues></_>
        <_>
          <internalNodes>0 -1 566 -0.013343272730708122</internalNodes>
          <leafValues>0.32755568623542786 -0.12705330550670624</leafValues></_>
        <_>
          <internalNodes>0 -1 567 0.030169948935508728</internalNodes>
          <leafValues>-0.12995865941047668 0.32147401571273804</leafValues></_>
        <_>
          <internalNodes>0 -1 568 0.0396038293838501</internalNodes>
          <leafValues>-0.23211747407913208 0.16791625320911407</leafValues></_>
        <_>
          <internalNodes>0 -1 569 -0.0033787828870117664</internalNodes>
          <leafValues>0.3583483099937439 -0.11526105552911758</leafValues></_>
        <_>
          <internalNodes>0 -1 570 0.12362967431545258</internalNodes>
          <leafValues>-0.10170403122901917 0.4466201961040497</leafValues></_>
        <_>
          <internalNodes>0 -1 571 -0.042319782078266144</internalNodes>
          <leafValues>0.4619626998901367 -0.09080670028924942</leafValues></_>
        <_>
          <internalNodes>0 -1 572 -0.05370689928531647</internalNodes>
          <leafValues>-0.5480559468269348 0.08021554350852966</leafValues></_>
        <_>
          <internalNodes>0 -1 573 -0.021060621365904808</internalNodes>
          <leafValues>-0.6684539318084717 0.05051204562187195</leafValues></_>
        <_>
          <internalNodes>0 -1 574 0.11946028470993042</internalNodes>
          <leafValues>-0.49255669116973877 0.07091119140386581</leafValues></_>
        <_>
          <internalNodes>0 -1 575 0.010821174830198288</internalNodes>
          <leafValues>-0.1530560404062271 0.30907464027404785</leafValues></_>
        <_>
          <internalNodes>0 -1 576 -0.014149033464491367</internalNodes>
          <leafValues>0.36492207646369934 -0.1102837547659874</leafValues></_>
        <_>
          <internalNodes>0 -1 577 0.003194116521626711</internalNodes>
          <leafValues>0.05690406635403633 -0.7629340887069702</leafValues></_>
        <_>
          <internalNodes>0 -1 578 0.044929079711437225</internalNodes>
          <leafValues>0.05476028844714165 -0.617123007774353</leafValues></_>
      </weakClassifiers></_>
  </stages>
  <features>
    <_>
      <rects>
        <_>10 4 5 15 -1.0</_>
        <_>10 9 5 5 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>5 9 15 8 -1.0</_>
        <_>10 9 5 8 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 7 15 10 -1.0</_>
        <_>14 7 5 10 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>5 1 12 12 -1.0</_>
        <_>5 5 12 4 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 4 5 15 -1.0</_>
        <_>11 9 5 5 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>1 7 6 9 -1.0</_>
        <_>4 7 3 9 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>6 17 10 6 -1.0</_>
        <_>6 20 10 3 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 9 10 8 -1.0</_>
        <_>14 9 5 8 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>5 4 8 10 -1.0</_>
        <_>5 4 4 5 2.0</_>
        <_>9 9 4 5 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>1 3 17 2 -1.0</_>
        <_>1 4 17 1 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>18 7 6 9 -1.0</_>
        <_>20 7 2 9 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>3 9 12 6 -1.0</_>
        <_>9 9 6 6 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 17 8 6 -1.0</_>
        <_>9 20 8 3 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 6 12 11 -1.0</_>
        <_>15 6 4 11 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 1 5 6 -1.0</_>
        <_>9 4 5 3 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 9 6 10 -1.0</_>
        <_>10 14 6 5 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>2 6 9 12 -1.0</_>
        <_>5 6 3 12 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 13 9 4 -1.0</_>
        <_>3 13 3 4 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>5 0 16 9 -1.0</_>
        <_>5 3 16 3 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>12 3 8 12 -1.0</_>
        <_>12 3 4 6 2.0</_>
        <_>16 9 4 6 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>5 17 14 6 -1.0</_>
        <_>5 19 14 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 4 6 10 -1.0</_>
        <_>9 9 6 5 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>3 6 2 14 -1.0</_>
        <_>4 6 1 14 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>13 6 9 10 -1.0</_>
        <_>16 6 3 10 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>6 19 14 2 -1.0</_>
        <_>6 20 14 1 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>2 5 12 14 -1.0</_>
        <_>6 5 4 14 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>8 4 9 3 -1.0</_>
        <_>8 5 9 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 14 4 6 -1.0</_>
        <_>10 16 4 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 8 10 9 -1.0</_>
        <_>14 8 5 9 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>3 6 20 12 -1.0</_>
        <_>13 6 10 12 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>2 17 21 3 -1.0</_>
        <_>9 18 7 1 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>7 5 8 3 -1.0</_>
        <_>7 6 8 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>8 3 8 3 -1.0</_>
        <_>8 4 8 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>3 4 8 6 -1.0</_>
        <_>3 4 4 3 2.0</_>
        <_>7 7 4 3 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>2 10 6 5 -1.0</_>
        <_>4 10 2 5 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>7 1 13 12 -1.0</_>
        <_>7 5 13 4 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 12 10 8 -1.0</_>
        <_>10 12 5 4 2.0</_>
        <_>15 16 5 4 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>15 10 6 4 -1.0</_>
        <_>17 10 2 4 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>1 1 6 16 -1.0</_>
        <_>3 1 2 16 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>6 15 14 6 -1.0</_>
        <_>6 17 14 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>4 8 10 6 -1.0</_>
        <_>9 8 5 6 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>12 3 4 6 -1.0</_>
        <_>12 5 4 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>2 6 18 6 -1.0</_>
        <_>11 6 9 6 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>4 4 17 14 -1.0</_>
        <_>4 11 17 7 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>4 5 13 16 -1.0</_>
        <_>4 13 13 8 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>6 17 10 6 -1.0</_>
        <_>6 19 10 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>7 11 9 12 -1.0</_>
        <_>7 15 9 4 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 6 6 12 -1.0</_>
        <_>2 6 2 12 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>16 2 6 8 -1.0</_>
        <_>16 2 3 4 2.0</_>
        <_>19 6 3 4 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>5 6 15 10 -1.0</_>
        <_>10 6 5 10 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>6 2 12 6 -1.0</_>
        <_>6 5 12 3 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>6 18 11 6 -1.0</_>
        <_>6 20 11 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>18 3 6 16 -1.0</_>
        <_>20 3 2 16 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 5 5 10 -1.0</_>
        <_>9 10 5 5 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>12 6 6 3 -1.0</_>
        <_>14 7 2 1 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>4 9 12 12 -1.0</_>
        <_>4 9 6 6 2.0</_>
        <_>10 15 6 6 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>2 10 20 10 -1.0</_>
        <_>2 15 20 5 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>4 11 6 2 -1.0</_>
        <_>6 11 2 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>2 10 16 9 -1.0</_>
        <_>10 10 8 9 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>2 7 2 10 -1.0</_>
        <_>3 7 1 10 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>8 8 4 15 -1.0</_>
        <_>10 8 2 15 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>16 10 6 4 -1.0</_>
        <_>18 10 2 4 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 9 7 12 -1.0</_>
        <_>9 15 7 6 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>5 2 1 21 -1.0</_>
        <_>5 9 1 7 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>15 6 9 13 -1.0</_>
        <_>18 6 3 13 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 18 3 6 -1.0</_>
        <_>9 20 3 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 3 4 6 -1.0</_>
        <_>10 5 4 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 2 5 2 -1.0</_>
        <_>11 3 5 1 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 10 10 4 -1.0</_>
        <_>15 10 5 4 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>2 10 6 6 -1.0</_>
        <_>5 10 3 6 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>2 9 3 6 -1.0</_>
        <_>3 9 1 6 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 0 17 9 -1.0</_>
        <_>0 3 17 3 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>4 3 13 3 -1.0</_>
        <_>4 4 13 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 16 5 3 -1.0</_>
        <_>10 17 5 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>7 3 12 20 -1.0</_>
        <_>13 3 6 20 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>18 6 4 13 -1.0</_>
        <_>20 6 2 13 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>7 7 14 6 -1.0</_>
        <_>7 10 14 3 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>12 4 9 12 -1.0</_>
        <_>12 10 9 6 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>8 4 13 3 -1.0</_>
        <_>8 5 13 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 16 5 6 -1.0</_>
        <_>9 18 5 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 7 6 10 -1.0</_>
        <_>2 7 2 10 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>18 2 4 12 -1.0</_>
        <_>18 2 2 6 2.0</_>
        <_>20 8 2 6 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 2 7 6 -1.0</_>
        <_>9 4 7 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>5 12 14 9 -1.0</_>
        <_>5 15 14 3 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>4 1 13 6 -1.0</_>
        <_>4 3 13 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 8 10 8 -1.0</_>
        <_>15 8 5 8 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>4 12 6 3 -1.0</_>
        <_>6 12 2 3 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>8 12 14 8 -1.0</_>
        <_>15 12 7 8 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 3 6 18 -1.0</_>
        <_>9 12 6 9 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>1 8 6 7 -1.0</_>
        <_>3 8 2 7 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>4 8 3 10 -1.0</_>
        <_>5 8 1 10 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>2 8 6 3 -1.0</_>
        <_>4 8 2 3 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>13 10 2 6 -1.0</_>
        <_>13 12 2 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>5 7 19 9 -1.0</_>
        <_>5 10 19 3 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 3 9 15 -1.0</_>
        <_>0 8 9 5 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 4 3 6 -1.0</_>
        <_>10 6 3 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>13 14 6 6 -1.0</_>
        <_>13 14 3 3 2.0</_>
        <_>16 17 3 3 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 6 6 13 -1.0</_>
        <_>2 6 2 13 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 2 4 6 -1.0</_>
        <_>9 4 4 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>14 9 9 6 -1.0</_>
        <_>17 9 3 6 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 14 9 2 -1.0</_>
        <_>14 14 3 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 8 5 12 -1.0</_>
        <_>10 14 5 6 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 7 15 12 -1.0</_>
        <_>5 7 5 12 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>3 6 16 10 -1.0</_>
        <_>3 11 16 5 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 10 6 3 -1.0</_>
        <_>0 11 6 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>6 2 15 9 -1.0</_>
        <_>11 2 5 9 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>6 15 12 9 -1.0</_>
        <_>6 18 12 3 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>4 18 12 3 -1.0</_>
        <_>4 19 12 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>4 3 6 6 -1.0</_>
        <_>4 3 3 3 2.0</_>
        <_>7 6 3 3 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>3 10 12 6 -1.0</_>
        <_>9 10 6 6 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>1 17 23 3 -1.0</_>
        <_>1 18 23 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>1 12 16 7 -1.0</_>
        <_>9 12 8 7 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>20 9 3 8 -1.0</_>
        <_>21 9 1 8 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>17 8 6 9 -1.0</_>
        <_>19 8 2 9 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 1 3 6 -1.0</_>
        <_>11 3 3 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 10 6 4 -1.0</_>
        <_>3 10 3 4 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>3 14 8 8 -1.0</_>
        <_>3 14 4 4 2.0</_>
        <_>7 18 4 4 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 0 8 6 -1.0</_>
        <_>9 2 8 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>7 16 10 6 -1.0</_>
        <_>7 19 10 3 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>6 20 10 2 -1.0</_>
        <_>6 21 10 1 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>3 11 6 4 -1.0</_>
        <_>5 11 2 4 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 4 14 8 -1.0</_>
        <_>9 4 7 4 2.0</_>
        <_>16 8 7 4 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>15 7 8 11 -1.0</_>
        <_>19 7 4 11 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>7 3 6 20 -1.0</_>
        <_>10 3 3 20 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>7 1 9 3 -1.0</_>
        <_>7 2 9 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>7 14 10 8 -1.0</_>
        <_>12 14 5 8 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 19 6 4 -1.0</_>
        <_>11 19 2 4 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 5 20 18 -1.0</_>
        <_>0 5 10 9 2.0</_>
        <_>10 14 10 9 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 9 6 6 -1.0</_>
        <_>13 11 2 2 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>8 4 3 6 -1.0</_>
        <_>9 6 1 2 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>13 12 4 4 -1.0</_>
        <_>13 12 2 2 2.0</_>
        <_>15 14 2 2 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>19 12 4 3 -1.0</_>
        <_>19 13 4 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>18 9 6 9 -1.0</_>
        <_>18 12 6 3 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>8 15 8 9 -1.0</_>
        <_>8 18 8 3 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>6 18 10 3 -1.0</_>
        <_>6 19 10 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>2 4 20 10 -1.0</_>
        <_>2 9 20 5 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>8 4 5 15 -1.0</_>
        <_>8 9 5 5 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 7 3 10 -1.0</_>
        <_>12 7 1 10 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>18 9 6 3 -1.0</_>
        <_>18 10 6 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>12 12 6 3 -1.0</_>
        <_>14 13 2 1 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>6 7 16 5 -1.0</_>
        <_>14 7 8 5 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>3 8 12 14 -1.0</_>
        <_>3 8 6 7 2.0</_>
        <_>9 15 6 7 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>16 9 6 7 -1.0</_>
        <_>18 9 2 7 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>5 1 10 16 -1.0</_>
        <_>5 1 5 8 2.0</_>
        <_>10 9 5 8 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>17 2 6 16 -1.0</_>
        <_>19 2 2 16 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>7 0 9 6 -1.0</_>
        <_>7 2 9 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>6 18 13 2 -1.0</_>
        <_>6 19 13 1 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>3 13 15 9 -1.0</_>
        <_>8 13 5 9 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>4 6 15 10 -1.0</_>
        <_>9 6 5 10 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>3 0 15 9 -1.0</_>
        <_>8 0 5 9 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 1 6 4 -1.0</_>
        <_>12 1 2 4 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>1 8 2 7 -1.0</_>
        <_>2 8 1 7 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 5 9 6 -1.0</_>
        <_>14 7 3 2 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 19 5 4 -1.0</_>
        <_>9 21 5 2 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 18 3 6 -1.0</_>
        <_>10 20 3 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>18 5 3 13 -1.0</_>
        <_>19 5 1 13 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>14 10 6 4 -1.0</_>
        <_>16 10 2 4 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 7 2 7 -1.0</_>
        <_>12 7 1 7 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>1 9 4 6 -1.0</_>
        <_>3 9 2 6 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 8 9 8 -1.0</_>
        <_>3 8 3 8 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>13 18 3 6 -1.0</_>
        <_>14 18 1 6 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 6 3 11 -1.0</_>
        <_>11 6 1 11 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>8 4 6 6 -1.0</_>
        <_>10 6 2 2 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>3 11 14 6 -1.0</_>
        <_>3 14 14 3 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>5 9 16 10 -1.0</_>
        <_>5 14 16 5 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 1 5 6 -1.0</_>
        <_>10 3 5 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>8 4 15 3 -1.0</_>
        <_>8 5 15 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>3 9 6 6 -1.0</_>
        <_>5 11 2 2 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>7 14 9 3 -1.0</_>
        <_>10 15 3 1 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>17 6 3 12 -1.0</_>
        <_>18 6 1 12 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>2 10 6 4 -1.0</_>
        <_>4 10 2 4 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 5 16 15 -1.0</_>
        <_>0 10 16 5 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 0 6 6 -1.0</_>
        <_>10 2 6 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 1 3 6 -1.0</_>
        <_>10 3 3 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>6 0 10 12 -1.0</_>
        <_>6 6 10 6 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>14 14 8 8 -1.0</_>
        <_>14 14 4 4 2.0</_>
        <_>18 18 4 4 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>6 13 3 6 -1.0</_>
        <_>7 15 1 2 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>1 7 6 9 -1.0</_>
        <_>1 10 6 3 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>13 7 2 6 -1.0</_>
        <_>13 9 2 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 0 6 6 -1.0</_>
        <_>11 0 2 6 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 9 3 6 -1.0</_>
        <_>10 11 1 2 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 11 3 3 -1.0</_>
        <_>10 11 1 3 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 13 6 1 -1.0</_>
        <_>12 13 2 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>8 4 1 6 -1.0</_>
        <_>8 6 1 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>5 18 19 6 -1.0</_>
        <_>5 20 19 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>14 5 8 15 -1.0</_>
        <_>14 10 8 5 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>5 5 3 14 -1.0</_>
        <_>6 5 1 14 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>14 5 6 9 -1.0</_>
        <_>16 8 2 3 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>7 8 6 7 -1.0</_>
        <_>10 8 3 7 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>6 10 8 11 -1.0</_>
        <_>10 10 4 11 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>18 6 3 11 -1.0</_>
        <_>19 6 1 11 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 9 6 1 -1.0</_>
        <_>12 9 2 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 3 6 20 -1.0</_>
        <_>14 3 3 20 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 10 5 6 -1.0</_>
        <_>9 12 5 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>4 11 18 6 -1.0</_>
        <_>13 11 9 6 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 1 5 3 -1.0</_>
        <_>0 2 5 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 5 6 3 -1.0</_>
        <_>12 6 2 1 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>3 18 18 1 -1.0</_>
        <_>9 18 6 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>8 9 16 6 -1.0</_>
        <_>16 9 8 6 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>1 6 6 2 -1.0</_>
        <_>3 6 2 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 19 3 5 -1.0</_>
        <_>12 19 1 5 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>18 7 6 13 -1.0</_>
        <_>20 7 2 13 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>6 2 11 4 -1.0</_>
        <_>6 4 11 2 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>1 10 3 5 -1.0</_>
        <_>2 10 1 5 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 3 5 20 -1.0</_>
        <_>9 13 5 10 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>8 7 15 6 -1.0</_>
        <_>8 10 15 3 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>2 5 10 10 -1.0</_>
        <_>2 10 10 5 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 11 5 3 -1.0</_>
        <_>9 12 5 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>5 11 11 2 -1.0</_>
        <_>5 12 11 1 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>6 8 13 10 -1.0</_>
        <_>6 13 13 5 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>1 9 18 5 -1.0</_>
        <_>10 9 9 5 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>6 5 8 4 -1.0</_>
        <_>6 5 4 2 2.0</_>
        <_>10 7 4 2 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>8 20 10 3 -1.0</_>
        <_>8 21 10 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>1 18 1 6 -1.0</_>
        <_>1 20 1 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>5 2 10 18 -1.0</_>
        <_>10 2 5 18 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>16 16 4 4 -1.0</_>
        <_>16 16 2 2 2.0</_>
        <_>18 18 2 2 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>14 5 3 6 -1.0</_>
        <_>15 7 1 2 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>7 18 3 6 -1.0</_>
        <_>8 18 1 6 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>6 5 16 10 -1.0</_>
        <_>14 5 8 10 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>7 11 10 8 -1.0</_>
        <_>12 11 5 8 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>20 7 2 3 -1.0</_>
        <_>21 7 1 3 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>19 0 4 21 -1.0</_>
        <_>19 7 4 7 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 8 5 3 -1.0</_>
        <_>0 9 5 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>8 4 8 12 -1.0</_>
        <_>8 10 8 6 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>7 13 4 4 -1.0</_>
        <_>7 13 2 2 2.0</_>
        <_>9 15 2 2 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>3 15 12 8 -1.0</_>
        <_>7 15 4 8 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 3 23 6 -1.0</_>
        <_>0 5 23 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>8 15 9 3 -1.0</_>
        <_>11 16 3 1 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 17 9 3 -1.0</_>
        <_>10 18 9 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>1 11 20 8 -1.0</_>
        <_>1 15 20 4 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>3 5 3 16 -1.0</_>
        <_>4 5 1 16 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>14 18 2 6 -1.0</_>
        <_>14 20 2 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>4 10 3 7 -1.0</_>
        <_>5 10 1 7 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>2 7 6 10 -1.0</_>
        <_>4 7 2 10 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>22 20 1 4 -1.0</_>
        <_>22 22 1 2 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>8 5 16 15 -1.0</_>
        <_>8 10 16 5 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>4 6 3 10 -1.0</_>
        <_>5 6 1 10 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 9 12 12 -1.0</_>
        <_>9 9 6 6 2.0</_>
        <_>15 15 6 6 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>12 3 6 6 -1.0</_>
        <_>14 5 2 2 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>17 8 3 9 -1.0</_>
        <_>18 8 1 9 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>4 14 9 6 -1.0</_>
        <_>7 16 3 2 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>3 7 3 12 -1.0</_>
        <_>4 7 1 12 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 6 6 6 -1.0</_>
        <_>11 8 2 2 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 11 6 6 -1.0</_>
        <_>11 11 2 6 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>4 13 9 3 -1.0</_>
        <_>7 14 3 1 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 3 5 3 -1.0</_>
        <_>10 4 5 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>4 14 15 9 -1.0</_>
        <_>9 14 5 9 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>3 5 18 15 -1.0</_>
        <_>9 5 6 15 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 0 1 6 -1.0</_>
        <_>0 3 1 3 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>13 14 6 3 -1.0</_>
        <_>15 15 2 1 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>1 8 16 4 -1.0</_>
        <_>1 10 16 2 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 10 8 3 -1.0</_>
        <_>10 11 8 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>17 10 6 5 -1.0</_>
        <_>19 10 2 5 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 12 9 3 -1.0</_>
        <_>9 13 9 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>16 9 3 6 -1.0</_>
        <_>17 9 1 6 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>6 2 2 10 -1.0</_>
        <_>6 7 2 5 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>8 11 6 6 -1.0</_>
        <_>10 13 2 2 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>7 11 6 6 -1.0</_>
        <_>9 13 2 2 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 18 12 6 -1.0</_>
        <_>10 18 6 3 2.0</_>
        <_>16 21 6 3 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>4 1 3 20 -1.0</_>
        <_>5 1 1 20 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>2 4 13 3 -1.0</_>
        <_>2 5 13 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>2 2 14 3 -1.0</_>
        <_>2 3 14 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>13 3 8 8 -1.0</_>
        <_>13 3 4 4 2.0</_>
        <_>17 7 4 4 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 0 2 3 -1.0</_>
        <_>1 0 1 3 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>18 0 3 16 -1.0</_>
        <_>19 0 1 16 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 2 3 4 -1.0</_>
        <_>12 2 1 4 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>14 1 6 18 -1.0</_>
        <_>14 7 6 6 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 4 12 18 -1.0</_>
        <_>15 4 4 18 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>15 3 3 21 -1.0</_>
        <_>16 3 1 21 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>16 6 3 3 -1.0</_>
        <_>17 6 1 3 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>4 14 6 1 -1.0</_>
        <_>6 14 2 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 21 7 2 -1.0</_>
        <_>9 22 7 1 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>1 16 22 6 -1.0</_>
        <_>1 18 22 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>5 15 6 6 -1.0</_>
        <_>5 15 3 3 2.0</_>
        <_>8 18 3 3 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>13 18 6 4 -1.0</_>
        <_>13 18 3 2 2.0</_>
        <_>16 20 3 2 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 3 6 12 -1.0</_>
        <_>9 9 6 6 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>3 16 4 4 -1.0</_>
        <_>3 16 2 2 2.0</_>
        <_>5 18 2 2 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>5 18 14 3 -1.0</_>
        <_>5 19 14 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>15 6 6 13 -1.0</_>
        <_>17 6 2 13 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>19 8 3 10 -1.0</_>
        <_>20 8 1 10 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 5 6 11 -1.0</_>
        <_>11 5 2 11 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>3 9 6 2 -1.0</_>
        <_>5 9 2 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>7 10 11 3 -1.0</_>
        <_>7 11 11 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 19 7 3 -1.0</_>
        <_>9 20 7 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 5 10 10 -1.0</_>
        <_>11 10 10 5 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>14 4 3 6 -1.0</_>
        <_>15 6 1 2 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>6 11 7 3 -1.0</_>
        <_>6 12 7 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>2 16 14 3 -1.0</_>
        <_>2 17 14 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>4 17 9 3 -1.0</_>
        <_>4 18 9 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>12 11 3 6 -1.0</_>
        <_>13 13 1 2 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>13 11 2 4 -1.0</_>
        <_>13 13 2 2 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>2 8 3 3 -1.0</_>
        <_>3 8 1 3 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>1 7 5 3 -1.0</_>
        <_>1 8 5 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 11 3 6 -1.0</_>
        <_>10 13 1 2 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>7 1 15 9 -1.0</_>
        <_>12 1 5 9 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>1 12 5 2 -1.0</_>
        <_>1 13 5 1 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>14 0 3 6 -1.0</_>
        <_>14 2 3 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>14 1 3 6 -1.0</_>
        <_>15 1 1 6 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>8 13 6 5 -1.0</_>
        <_>10 13 2 5 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>8 4 4 18 -1.0</_>
        <_>10 4 2 18 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>5 13 18 7 -1.0</_>
        <_>11 13 6 7 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 11 3 6 -1.0</_>
        <_>12 11 1 6 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 0 3 8 -1.0</_>
        <_>10 4 3 4 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>4 3 3 17 -1.0</_>
        <_>5 3 1 17 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>6 4 3 13 -1.0</_>
        <_>7 4 1 13 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>15 9 6 6 -1.0</_>
        <_>17 11 2 2 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>7 12 16 4 -1.0</_>
        <_>7 14 16 2 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>4 4 18 12 -1.0</_>
        <_>4 8 18 4 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 9 4 6 -1.0</_>
        <_>9 9 2 3 2.0</_>
        <_>11 12 2 3 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>12 5 3 9 -1.0</_>
        <_>13 8 1 3 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>21 0 2 2 -1.0</_>
        <_>21 0 1 1 2.0</_>
        <_>22 1 1 1 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>17 0 3 22 -1.0</_>
        <_>18 0 1 22 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>1 10 14 14 -1.0</_>
        <_>1 10 7 7 2.0</_>
        <_>8 17 7 7 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 12 23 9 -1.0</_>
        <_>0 15 23 3 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>8 18 9 4 -1.0</_>
        <_>11 18 3 4 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 4 1 6 -1.0</_>
        <_>11 6 1 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>1 6 15 18 -1.0</_>
        <_>6 12 5 6 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>12 2 2 3 -1.0</_>
        <_>12 3 2 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>4 7 10 9 -1.0</_>
        <_>9 7 5 9 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>6 18 14 6 -1.0</_>
        <_>6 20 14 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>15 9 6 7 -1.0</_>
        <_>17 9 2 7 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 10 6 4 -1.0</_>
        <_>9 10 3 2 2.0</_>
        <_>12 12 3 2 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>5 4 12 3 -1.0</_>
        <_>5 5 12 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>17 8 6 5 -1.0</_>
        <_>19 8 2 5 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>6 2 2 6 -1.0</_>
        <_>6 4 2 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>18 8 4 3 -1.0</_>
        <_>18 9 4 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 9 3 3 -1.0</_>
        <_>10 10 3 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 11 6 3 -1.0</_>
        <_>11 12 6 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 12 3 4 -1.0</_>
        <_>11 12 1 4 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>15 9 8 12 -1.0</_>
        <_>15 13 8 4 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>14 7 7 10 -1.0</_>
        <_>14 12 7 5 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>12 1 4 19 -1.0</_>
        <_>14 1 2 19 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>5 12 15 10 -1.0</_>
        <_>10 12 5 10 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>2 9 3 3 -1.0</_>
        <_>2 10 3 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 11 3 3 -1.0</_>
        <_>12 12 1 1 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 10 3 3 -1.0</_>
        <_>12 10 1 3 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 15 8 6 -1.0</_>
        <_>9 17 8 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 19 6 3 -1.0</_>
        <_>11 20 6 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>15 11 2 9 -1.0</_>
        <_>15 14 2 3 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 5 6 6 -1.0</_>
        <_>13 7 2 2 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>3 3 15 8 -1.0</_>
        <_>8 3 5 8 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>18 9 6 2 -1.0</_>
        <_>20 9 2 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 6 11 12 -1.0</_>
        <_>11 10 11 4 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 4 2 12 -1.0</_>
        <_>12 4 1 12 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>15 0 2 5 -1.0</_>
        <_>16 0 1 5 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>1 4 22 3 -1.0</_>
        <_>1 5 22 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>4 4 3 15 -1.0</_>
        <_>5 4 1 15 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 5 6 6 -1.0</_>
        <_>12 5 2 6 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 9 5 10 -1.0</_>
        <_>9 14 5 5 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 3 3 6 -1.0</_>
        <_>11 5 3 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>6 3 14 3 -1.0</_>
        <_>6 4 14 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>5 1 3 23 -1.0</_>
        <_>6 1 1 23 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>4 17 15 3 -1.0</_>
        <_>4 18 15 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 16 3 6 -1.0</_>
        <_>10 18 3 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>1 18 22 3 -1.0</_>
        <_>1 19 22 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>2 9 5 2 -1.0</_>
        <_>2 10 5 1 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>6 20 14 3 -1.0</_>
        <_>6 21 14 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>13 3 6 19 -1.0</_>
        <_>15 3 2 19 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>18 13 3 3 -1.0</_>
        <_>19 13 1 3 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>1 9 21 6 -1.0</_>
        <_>1 11 21 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>4 9 16 6 -1.0</_>
        <_>4 11 16 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>17 21 6 3 -1.0</_>
        <_>19 22 2 1 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 0 2 6 -1.0</_>
        <_>12 0 1 6 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>6 4 10 9 -1.0</_>
        <_>11 4 5 9 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>12 9 3 10 -1.0</_>
        <_>13 9 1 10 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>2 8 21 7 -1.0</_>
        <_>9 8 7 7 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 16 4 6 -1.0</_>
        <_>10 18 4 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>3 2 17 18 -1.0</_>
        <_>3 8 17 6 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>8 5 3 9 -1.0</_>
        <_>9 8 1 3 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>5 10 9 6 -1.0</_>
        <_>8 12 3 2 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 6 2 9 -1.0</_>
        <_>11 6 1 9 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>8 7 6 2 -1.0</_>
        <_>10 7 2 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>4 4 12 19 -1.0</_>
        <_>8 4 4 19 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>2 9 6 9 -1.0</_>
        <_>4 12 2 3 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>2 9 20 6 -1.0</_>
        <_>12 9 10 6 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 17 6 6 -1.0</_>
        <_>10 19 6 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>1 11 5 6 -1.0</_>
        <_>1 13 5 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>5 4 2 4 -1.0</_>
        <_>5 4 1 2 2.0</_>
        <_>6 6 1 2 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>15 4 4 4 -1.0</_>
        <_>15 4 2 2 2.0</_>
        <_>17 6 2 2 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>5 10 10 6 -1.0</_>
        <_>10 10 5 6 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>5 1 15 13 -1.0</_>
        <_>10 1 5 13 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 3 8 3 -1.0</_>
        <_>9 4 8 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>20 9 3 3 -1.0</_>
        <_>20 10 3 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 11 5 2 -1.0</_>
        <_>11 12 5 1 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 11 11 2 -1.0</_>
        <_>10 12 11 1 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>4 9 10 4 -1.0</_>
        <_>4 11 10 2 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>8 2 6 18 -1.0</_>
        <_>8 11 6 9 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>6 19 12 3 -1.0</_>
        <_>6 20 12 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>14 15 3 3 -1.0</_>
        <_>15 16 1 1 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>2 8 12 9 -1.0</_>
        <_>2 11 12 3 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>4 13 6 3 -1.0</_>
        <_>6 14 2 1 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>8 8 2 6 -1.0</_>
        <_>8 10 2 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>7 11 3 6 -1.0</_>
        <_>8 13 1 2 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 9 9 4 -1.0</_>
        <_>11 11 9 2 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 6 12 13 -1.0</_>
        <_>15 6 4 13 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>12 10 5 3 -1.0</_>
        <_>12 11 5 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>12 11 4 2 -1.0</_>
        <_>12 12 4 1 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>2 15 18 3 -1.0</_>
        <_>2 16 18 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>7 17 14 3 -1.0</_>
        <_>7 18 14 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>8 1 4 3 -1.0</_>
        <_>8 2 4 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 19 3 5 -1.0</_>
        <_>11 19 1 5 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 2 3 11 -1.0</_>
        <_>11 2 1 11 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 3 2 6 -1.0</_>
        <_>11 5 2 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 2 3 3 -1.0</_>
        <_>10 3 3 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>5 18 3 6 -1.0</_>
        <_>6 18 1 6 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>5 15 4 4 -1.0</_>
        <_>5 15 2 2 2.0</_>
        <_>7 17 2 2 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>1 8 6 12 -1.0</_>
        <_>3 12 2 4 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 10 14 12 -1.0</_>
        <_>0 10 7 6 2.0</_>
        <_>7 16 7 6 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 7 6 6 -1.0</_>
        <_>9 10 6 3 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>8 2 12 18 -1.0</_>
        <_>12 2 4 18 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 6 3 10 -1.0</_>
        <_>12 6 1 10 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>20 8 3 3 -1.0</_>
        <_>20 9 3 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 8 4 13 -1.0</_>
        <_>12 8 2 13 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 11 8 11 -1.0</_>
        <_>13 11 4 11 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>5 8 3 16 -1.0</_>
        <_>6 8 1 16 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 2 2 3 -1.0</_>
        <_>11 2 1 3 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>6 6 6 15 -1.0</_>
        <_>8 6 2 15 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 11 6 9 -1.0</_>
        <_>11 11 2 9 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 6 8 4 -1.0</_>
        <_>9 6 4 2 2.0</_>
        <_>13 8 4 2 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 18 6 3 -1.0</_>
        <_>9 19 6 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>7 16 8 3 -1.0</_>
        <_>7 17 8 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>16 18 4 2 -1.0</_>
        <_>16 18 2 1 2.0</_>
        <_>18 19 2 1 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>4 6 15 17 -1.0</_>
        <_>9 6 5 17 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>8 5 9 15 -1.0</_>
        <_>8 10 9 5 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>18 2 4 8 -1.0</_>
        <_>18 2 2 4 2.0</_>
        <_>20 6 2 4 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 14 6 3 -1.0</_>
        <_>11 15 2 1 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>14 13 6 3 -1.0</_>
        <_>16 14 2 1 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>6 4 15 3 -1.0</_>
        <_>6 5 15 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>15 11 9 4 -1.0</_>
        <_>18 11 3 4 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 0 8 21 -1.0</_>
        <_>10 7 8 7 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>1 8 3 9 -1.0</_>
        <_>2 8 1 9 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>5 11 3 6 -1.0</_>
        <_>6 13 1 2 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 10 3 9 -1.0</_>
        <_>10 13 1 3 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>13 11 6 6 -1.0</_>
        <_>15 13 2 2 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>18 8 2 12 -1.0</_>
        <_>18 12 2 4 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>3 16 20 6 -1.0</_>
        <_>3 19 20 3 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 11 5 12 -1.0</_>
        <_>9 17 5 6 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>5 13 2 6 -1.0</_>
        <_>5 13 1 3 2.0</_>
        <_>6 16 1 3 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>5 18 6 5 -1.0</_>
        <_>7 18 2 5 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 8 3 6 -1.0</_>
        <_>10 10 1 2 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 10 2 2 -1.0</_>
        <_>12 10 1 2 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 9 3 15 -1.0</_>
        <_>11 9 1 15 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>18 9 6 6 -1.0</_>
        <_>18 11 6 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>5 15 15 7 -1.0</_>
        <_>10 15 5 7 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>3 0 2 2 -1.0</_>
        <_>4 0 1 2 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 14 6 3 -1.0</_>
        <_>0 15 6 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>4 4 3 17 -1.0</_>
        <_>5 4 1 17 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>4 18 6 2 -1.0</_>
        <_>4 18 3 1 2.0</_>
        <_>7 19 3 1 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>2 4 8 15 -1.0</_>
        <_>2 9 8 5 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>3 4 11 15 -1.0</_>
        <_>3 9 11 5 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>17 10 7 3 -1.0</_>
        <_>17 11 7 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>7 11 14 2 -1.0</_>
        <_>7 12 14 1 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 10 4 4 -1.0</_>
        <_>11 12 4 2 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>1 8 15 15 -1.0</_>
        <_>6 13 5 5 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>14 3 8 2 -1.0</_>
        <_>18 3 4 2 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>8 0 15 10 -1.0</_>
        <_>13 0 5 10 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>8 10 9 12 -1.0</_>
        <_>11 10 3 12 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 7 4 4 -1.0</_>
        <_>11 7 2 4 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 7 6 6 -1.0</_>
        <_>11 7 2 6 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 4 6 7 -1.0</_>
        <_>13 4 2 7 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>4 4 15 6 -1.0</_>
        <_>9 6 5 2 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>5 3 16 3 -1.0</_>
        <_>5 4 16 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>5 8 18 8 -1.0</_>
        <_>5 12 18 4 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>7 1 12 9 -1.0</_>
        <_>11 1 4 9 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>6 10 4 6 -1.0</_>
        <_>6 12 4 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>6 10 9 2 -1.0</_>
        <_>6 11 9 1 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>2 14 5 3 -1.0</_>
        <_>2 15 5 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 9 12 6 -1.0</_>
        <_>0 11 12 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 15 4 3 -1.0</_>
        <_>12 15 2 3 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 9 5 10 -1.0</_>
        <_>11 14 5 5 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>21 3 1 2 -1.0</_>
        <_>21 4 1 1 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>15 7 6 2 -1.0</_>
        <_>17 7 2 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>17 6 3 13 -1.0</_>
        <_>18 6 1 13 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>13 6 9 14 -1.0</_>
        <_>16 6 3 14 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>16 14 7 3 -1.0</_>
        <_>16 15 7 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>5 8 15 7 -1.0</_>
        <_>10 8 5 7 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>2 12 6 4 -1.0</_>
        <_>4 12 2 4 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>7 9 6 6 -1.0</_>
        <_>9 11 2 2 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 12 6 6 -1.0</_>
        <_>11 14 2 2 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>4 11 14 6 -1.0</_>
        <_>4 14 14 3 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>20 7 4 12 -1.0</_>
        <_>22 7 2 12 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>19 5 3 9 -1.0</_>
        <_>20 5 1 9 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>8 6 9 4 -1.0</_>
        <_>8 8 9 2 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 7 9 3 -1.0</_>
        <_>13 8 3 1 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>15 0 3 7 -1.0</_>
        <_>16 0 1 7 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 8 6 2 -1.0</_>
        <_>13 8 2 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 11 1 4 -1.0</_>
        <_>9 13 1 2 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>6 10 3 9 -1.0</_>
        <_>7 13 1 3 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 8 6 11 -1.0</_>
        <_>14 8 3 11 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>15 13 6 3 -1.0</_>
        <_>17 14 2 1 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>1 16 20 3 -1.0</_>
        <_>1 17 20 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 8 16 7 -1.0</_>
        <_>8 8 8 7 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>2 9 20 15 -1.0</_>
        <_>2 14 20 5 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 6 7 3 -1.0</_>
        <_>0 7 7 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>1 17 22 3 -1.0</_>
        <_>1 18 22 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>7 8 5 6 -1.0</_>
        <_>7 10 5 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>4 11 11 2 -1.0</_>
        <_>4 12 11 1 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 11 8 9 -1.0</_>
        <_>13 11 4 9 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>5 10 3 3 -1.0</_>
        <_>6 10 1 3 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 13 6 3 -1.0</_>
        <_>12 13 2 3 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 0 6 12 -1.0</_>
        <_>11 4 2 4 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>16 9 8 4 -1.0</_>
        <_>20 9 4 4 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>15 12 6 9 -1.0</_>
        <_>17 15 2 3 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>7 9 4 6 -1.0</_>
        <_>7 11 4 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>7 9 6 6 -1.0</_>
        <_>7 11 6 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>12 18 6 3 -1.0</_>
        <_>14 19 2 1 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>1 7 12 8 -1.0</_>
        <_>1 11 12 4 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>1 10 4 3 -1.0</_>
        <_>1 11 4 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>12 4 8 19 -1.0</_>
        <_>16 4 4 19 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>8 12 6 9 -1.0</_>
        <_>10 12 2 9 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>7 8 6 4 -1.0</_>
        <_>7 8 3 2 2.0</_>
        <_>10 10 3 2 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>13 0 6 16 -1.0</_>
        <_>13 0 3 8 2.0</_>
        <_>16 8 3 8 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 5 8 10 -1.0</_>
        <_>10 10 8 5 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>12 11 3 3 -1.0</_>
        <_>12 12 3 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>6 1 3 22 -1.0</_>
        <_>7 1 1 22 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>5 13 17 4 -1.0</_>
        <_>5 15 17 2 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>7 10 6 10 -1.0</_>
        <_>9 10 2 10 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 9 2 15 -1.0</_>
        <_>12 9 1 15 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 7 6 9 -1.0</_>
        <_>13 7 2 9 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>18 22 6 2 -1.0</_>
        <_>18 22 3 1 2.0</_>
        <_>21 23 3 1 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>19 4 4 6 -1.0</_>
        <_>19 4 2 3 2.0</_>
        <_>21 7 2 3 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>4 2 3 21 -1.0</_>
        <_>5 9 1 7 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>6 14 4 6 -1.0</_>
        <_>6 14 2 3 2.0</_>
        <_>8 17 2 3 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>16 8 2 6 -1.0</_>
        <_>16 10 2 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 10 6 3 -1.0</_>
        <_>11 11 6 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>14 10 3 2 -1.0</_>
        <_>14 11 3 1 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 11 7 2 -1.0</_>
        <_>11 12 7 1 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>6 7 4 9 -1.0</_>
        <_>8 7 2 9 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>3 7 3 11 -1.0</_>
        <_>4 7 1 11 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>15 9 2 6 -1.0</_>
        <_>15 11 2 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>18 16 2 2 -1.0</_>
        <_>18 16 1 1 2.0</_>
        <_>19 17 1 1 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 6 12 13 -1.0</_>
        <_>6 6 6 13 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>12 8 4 3 -1.0</_>
        <_>14 8 2 3 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 7 6 16 -1.0</_>
        <_>14 7 3 16 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 15 6 6 -1.0</_>
        <_>11 17 2 2 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>17 4 3 15 -1.0</_>
        <_>18 4 1 15 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>2 8 14 16 -1.0</_>
        <_>2 8 7 8 2.0</_>
        <_>9 16 7 8 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 4 2 2 -1.0</_>
        <_>0 5 2 1 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>4 7 11 6 -1.0</_>
        <_>4 10 11 3 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 7 19 6 -1.0</_>
        <_>0 10 19 3 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>13 9 4 6 -1.0</_>
        <_>13 11 4 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 7 14 6 -1.0</_>
        <_>10 9 14 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>1 3 12 18 -1.0</_>
        <_>1 9 12 6 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>15 8 2 7 -1.0</_>
        <_>16 8 1 7 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>4 2 20 6 -1.0</_>
        <_>4 4 20 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>15 4 6 2 -1.0</_>
        <_>18 4 3 2 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>5 1 15 8 -1.0</_>
        <_>10 1 5 8 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 18 4 3 -1.0</_>
        <_>10 19 4 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>15 7 4 6 -1.0</_>
        <_>15 9 4 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 16 3 3 -1.0</_>
        <_>12 16 1 3 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>14 6 8 15 -1.0</_>
        <_>14 11 8 5 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>12 12 4 6 -1.0</_>
        <_>12 12 2 3 2.0</_>
        <_>14 15 2 3 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>3 17 20 3 -1.0</_>
        <_>3 18 20 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 9 1 6 -1.0</_>
        <_>10 11 1 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>8 4 9 9 -1.0</_>
        <_>8 7 9 3 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 2 10 12 -1.0</_>
        <_>14 2 5 12 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 3 8 15 -1.0</_>
        <_>15 3 4 15 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>2 8 3 7 -1.0</_>
        <_>3 8 1 7 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>2 6 18 2 -1.0</_>
        <_>2 6 9 1 2.0</_>
        <_>11 7 9 1 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>18 0 3 24 -1.0</_>
        <_>19 0 1 24 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 5 6 14 -1.0</_>
        <_>11 5 2 14 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>4 15 3 6 -1.0</_>
        <_>4 18 3 3 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>3 4 6 12 -1.0</_>
        <_>5 4 2 12 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>15 10 9 6 -1.0</_>
        <_>18 12 3 2 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>18 11 2 3 -1.0</_>
        <_>18 12 2 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>16 10 4 6 -1.0</_>
        <_>16 10 2 3 2.0</_>
        <_>18 13 2 3 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 6 4 17 -1.0</_>
        <_>12 6 2 17 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 6 6 8 -1.0</_>
        <_>12 6 2 8 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>5 15 13 8 -1.0</_>
        <_>5 19 13 4 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 17 5 2 -1.0</_>
        <_>9 18 5 1 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>3 15 18 9 -1.0</_>
        <_>9 18 6 3 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>14 14 9 3 -1.0</_>
        <_>17 15 3 1 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>7 5 14 7 -1.0</_>
        <_>14 5 7 7 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 5 21 3 -1.0</_>
        <_>0 6 21 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>4 5 15 12 -1.0</_>
        <_>9 9 5 4 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 10 9 4 -1.0</_>
        <_>10 12 9 2 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 10 13 4 -1.0</_>
        <_>11 12 13 2 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 0 3 3 -1.0</_>
        <_>11 0 1 3 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>13 1 9 15 -1.0</_>
        <_>13 6 9 5 3.0</_>
      </rects></_>
  </features>
</cascade>
</opencv_storage>
