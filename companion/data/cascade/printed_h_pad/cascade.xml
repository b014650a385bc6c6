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
  <stageNum>14</stageNum>
  <stages>
    <!-- stage 0 -->
    <_>
      <maxWeakCount>5</maxWeakCount>
      <stageThreshold>-1.2489832639694214</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 0 -0.07785026729106903</internalNodes>
          <leafValues>0.7692370414733887 -0.8096296787261963</leafValues></_>
        <_>
          <internalNodes>0 -1 1 0.06346374750137329</internalNodes>
          <leafValues>-0.7790607213973999 0.7435154318809509</leafValues></_>
        <_>
          <internalNodes>0 -1 2 -0.006647101603448391</internalNodes>
          <leafValues>0.5995730757713318 -0.8355403542518616</leafValues></_>
        <_>
          <internalNodes>0 -1 3 -0.06812654435634613</internalNodes>
          <leafValues>0.6644449234008789 -0.7106400728225708</leafValues></_>
        <_>
          <internalNodes>0 -1 4 0.013763384893536568</internalNodes>
          <leafValues>-0.8672156929969788 0.5109026432037354</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>4</maxWeakCount>
      <stageThreshold>-1.8151113986968994</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 5 0.0018404237926006317</internalNodes>
          <leafValues>-0.8951559662818909 0.5411151051521301</leafValues></_>
        <_>
          <internalNodes>0 -1 6 0.045883700251579285</internalNodes>
          <leafValues>-0.7837968468666077 0.6129066348075867</leafValues></_>
        <_>
          <internalNodes>0 -1 7 0.328110933303833</internalNodes>
          <leafValues>-0.7310027480125427 0.552949845790863</leafValues></_>
        <_>
          <internalNodes>0 -1 8 0.07465695589780807</internalNodes>
          <leafValues>-0.841326892375946 0.37675735354423523</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>6</maxWeakCount>
      <stageThreshold>-2.1759026050567627</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 9 -0.007587287575006485</internalNodes>
          <leafValues>0.5185235738754272 -0.8250917792320251</leafValues></_>
        <_>
          <internalNodes>0 -1 10 -0.09144918620586395</internalNodes>
          <leafValues>0.4731476902961731 -0.7954905033111572</leafValues></_>
        <_>
          <internalNodes>0 -1 11 0.0427064374089241</internalNodes>
          <leafValues>-0.7629446387290955 0.4708387553691864</leafValues></_>
        <_>
          <internalNodes>0 -1 12 0.003926767967641354</internalNodes>
          <leafValues>-0.8250438570976257 0.32659655809402466</leafValues></_>
        <_>
          <internalNodes>0 -1 13 0.06474577635526657</internalNodes>
          <leafValues>-0.7261883020401001 0.4523507058620453</leafValues></_>
        <_>
          <internalNodes>0 -1 14 -0.03446227312088013</internalNodes>
          <leafValues>0.41225215792655945 -0.7362992763519287</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>9</maxWeakCount>
      <stageThreshold>-2.1328749656677246</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 15 -0.0482584610581398</internalNodes>
          <leafValues>0.571945071220398 -0.6162036061286926</leafValues></_>
        <_>
          <internalNodes>0 -1 16 -0.0015716650523245335</internalNodes>
          <leafValues>0.38325050473213196 -0.8316663503646851</leafValues></_>
        <_>
          <internalNodes>0 -1 17 0.07346022874116898</internalNodes>
          <leafValues>-0.7177329659461975 0.46202486753463745</leafValues></_>
        <_>
          <internalNodes>0 -1 18 0.0036573426332324743</internalNodes>
          <leafValues>-0.7301847338676453 0.36984482407569885</leafValues></_>
        <_>
          <internalNodes>0 -1 19 -0.03174693137407303</internalNodes>
          <leafValues>0.4087752103805542 -0.6656618714332581</leafValues></_>
        <_>
          <internalNodes>0 -1 20 0.014514584094285965</internalNodes>
          <leafValues>-0.778408944606781 0.3027232885360718</leafValues></_>
        <_>
          <internalNodes>0 -1 21 0.007963063195347786</internalNodes>
          <leafValues>-0.6361243724822998 0.2764410078525543</leafValues></_>
        <_>
          <internalNodes>0 -1 22 0.13473564386367798</internalNodes>
          <leafValues>-0.6594110727310181 0.3051975667476654</leafValues></_>
        <_>
          <internalNodes>0 -1 23 0.013838345184922218</internalNodes>
          <leafValues>-0.5490216612815857 0.2859478294849396</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>10</maxWeakCount>
      <stageThreshold>-2.050762176513672</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 24 0.16312026977539062</internalNodes>
          <leafValues>-0.8097764253616333 0.3986196517944336</leafValues></_>
        <_>
          <internalNodes>0 -1 25 -0.006997463293373585</internalNodes>
          <leafValues>0.29413771629333496 -0.8527446985244751</leafValues></_>
        <_>
          <internalNodes>0 -1 26 0.12783974409103394</internalNodes>
          <leafValues>-0.6817623376846313 0.39527571201324463</leafValues></_>
        <_>
          <internalNodes>0 -1 27 0.19841954112052917</internalNodes>
          <leafValues>-0.6889923810958862 0.35451576113700867</leafValues></_>
        <_>
          <internalNodes>0 -1 28 0.003682154230773449</internalNodes>
          <leafValues>-0.7329316735267639 0.3150869905948639</leafValues></_>
        <_>
          <internalNodes>0 -1 29 0.010784197598695755</internalNodes>
          <leafValues>-0.7105228304862976 0.26677238941192627</leafValues></_>
        <_>
          <internalNodes>0 -1 30 0.05434209108352661</internalNodes>
          <leafValues>-0.6057797074317932 0.30943742394447327</leafValues></_>
        <_>
          <internalNodes>0 -1 31 0.030039507895708084</internalNodes>
          <leafValues>-0.643977165222168 0.2784428894519806</leafValues></_>
        <_>
          <internalNodes>0 -1 32 0.10032814741134644</internalNodes>
          <leafValues>-0.5279468297958374 0.33829614520072937</leafValues></_>
        <_>
          <internalNodes>0 -1 33 -0.0029271477833390236</internalNodes>
          <leafValues>0.22020773589611053 -0.7149609923362732</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>16</maxWeakCount>
      <stageThreshold>-2.1731247901916504</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 34 0.05447966605424881</internalNodes>
          <leafValues>-0.5900316834449768 0.4065732955932617</leafValues></_>
        <_>
          <internalNodes>0 -1 35 -0.0057273562997579575</internalNodes>
          <leafValues>0.2970714867115021 -0.7481565475463867</leafValues></_>
        <_>
          <internalNodes>0 -1 36 -0.046685781329870224</internalNodes>
          <leafValues>0.32556670904159546 -0.7116284966468811</leafValues></_>
        <_>
          <internalNodes>0 -1 37 -0.06505323946475983</internalNodes>
          <leafValues>0.27274826169013977 -0.6636043190956116</leafValues></_>
        <_>
          <internalNodes>0 -1 38 0.004155182279646397</internalNodes>
          <leafValues>-0.6490881443023682 0.30046072602272034</leafValues></_>
        <_>
          <internalNodes>0 -1 39 0.005633031949400902</internalNodes>
          <leafValues>-0.7958657145500183 0.20346949994564056</leafValues></_>
        <_>
          <internalNodes>0 -1 40 -0.001994481310248375</internalNodes>
          <leafValues>0.22235499322414398 -0.6758699417114258</leafValues></_>
        <_>
          <internalNodes>0 -1 41 0.11567695438861847</internalNodes>
          <leafValues>-0.537587583065033 0.2931636571884155</leafValues></_>
        <_>
          <internalNodes>0 -1 42 -0.009452197700738907</internalNodes>
          <leafValues>0.24787430465221405 -0.5712965130805969</leafValues></_>
        <_>
          <internalNodes>0 -1 43 0.15656286478042603</internalNodes>
          <leafValues>-0.540138304233551 0.22987598180770874</leafValues></_>
        <_>
          <internalNodes>0 -1 44 -0.0017463075928390026</internalNodes>
          <leafValues>-0.6237317323684692 0.17425499856472015</leafValues></_>
        <_>
          <internalNodes>0 -1 45 0.051360514014959335</internalNodes>
          <leafValues>-0.6136305928230286 0.172563835978508</leafValues></_>
        <_>
          <internalNodes>0 -1 46 -0.0015270609874278307</internalNodes>
          <leafValues>-0.5757522583007812 0.16474369168281555</leafValues></_>
        <_>
          <internalNodes>0 -1 47 0.010765042155981064</internalNodes>
          <leafValues>-0.23898811638355255 0.410333514213562</leafValues></_>
        <_>
          <internalNodes>0 -1 48 0.007002471014857292</internalNodes>
          <leafValues>-0.43370282649993896 0.2649497091770172</leafValues></_>
        <_>
          <internalNodes>0 -1 49 0.0363859198987484</internalNodes>
          <leafValues>-0.38683709502220154 0.27976223826408386</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 6 -->
    <_>
      <maxWeakCount>18</maxWeakCount>
      <stageThreshold>-2.198204278945923</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 50 0.09043513238430023</internalNodes>
          <leafValues>-0.6602228879928589 0.38182297348976135</leafValues></_>
        <_>
          <internalNodes>0 -1 51 0.007823698222637177</internalNodes>
          <leafValues>-0.7633740305900574 0.28069257736206055</leafValues></_>
        <_>
          <internalNodes>0 -1 52 0.10573042929172516</internalNodes>
          <leafValues>-0.5617192387580872 0.34445425868034363</leafValues></_>
        <_>
          <internalNodes>0 -1 53 0.0826161652803421</internalNodes>
          <leafValues>-0.6894262433052063 0.2775759994983673</leafValues></_>
        <_>
          <internalNodes>0 -1 54 -0.0033070973586291075</internalNodes>
          <leafValues>0.221917062997818 -0.775698184967041</leafValues></_>
        <_>
          <internalNodes>0 -1 55 0.4090074300765991</internalNodes>
          <leafValues>-0.6589261889457703 0.2747091054916382</leafValues></_>
        <_>
          <internalNodes>0 -1 56 0.05188484489917755</internalNodes>
          <leafValues>-0.6115168333053589 0.24933119118213654</leafValues></_>
        <_>
          <internalNodes>0 -1 57 0.09695492684841156</internalNodes>
          <leafValues>-0.6343331336975098 0.22430254518985748</leafValues></_>
        <_>
          <internalNodes>0 -1 58 0.004664077423512936</internalNodes>
          <leafValues>-0.5410848259925842 0.19894565641880035</leafValues></_>
        <_>
          <internalNodes>0 -1 59 -0.03066948801279068</internalNodes>
          <leafValues>0.2008705884218216 -0.5202252864837646</leafValues></_>
        <_>
          <internalNodes>0 -1 60 -0.013484640046954155</internalNodes>
          <leafValues>0.23179763555526733 -0.4977893531322479</leafValues></_>
        <_>
          <internalNodes>0 -1 61 0.012713231146335602</internalNodes>
          <leafValues>-0.3660374581813812 0.27093395590782166</leafValues></_>
        <_>
          <internalNodes>0 -1 62 -0.00038731706445105374</internalNodes>
          <leafValues>0.15908098220825195 -0.5566031336784363</leafValues></_>
        <_>
          <internalNodes>0 -1 63 -0.01989685744047165</internalNodes>
          <leafValues>0.21552389860153198 -0.40679654479026794</leafValues></_>
        <_>
          <internalNodes>0 -1 64 -0.0040151323191821575</internalNodes>
          <leafValues>-0.6439844369888306 0.13784828782081604</leafValues></_>
        <_>
          <internalNodes>0 -1 65 -0.001101812464185059</internalNodes>
          <leafValues>0.13104407489299774 -0.5984647274017334</leafValues></_>
        <_>
          <internalNodes>0 -1 66 0.008213214576244354</internalNodes>
          <leafValues>-0.4714893102645874 0.1965189427137375</leafValues></_>
        <_>
          <internalNodes>0 -1 67 -0.0007938564522191882</internalNodes>
          <leafValues>-0.5348089337348938 0.13962045311927795</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 7 -->
    <_>
      <maxWeakCount>25</maxWeakCount>
      <stageThreshold>-2.2621052265167236</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 68 -0.0046410891227424145</internalNodes>
          <leafValues>0.23633630573749542 -0.8191291689872742</leafValues></_>
        <_>
          <internalNodes>0 -1 69 0.043381888419389725</internalNodes>
          <leafValues>-0.6298582553863525 0.29076921939849854</leafValues></_>
        <_>
          <internalNodes>0 -1 70 0.09993932396173477</internalNodes>
          <leafValues>-0.6030087471008301 0.2584846317768097</leafValues></_>
        <_>
          <internalNodes>0 -1 71 0.009181748144328594</internalNodes>
          <leafValues>-0.6379215717315674 0.25552335381507874</leafValues></_>
        <_>
          <internalNodes>0 -1 72 -0.06427093595266342</internalNodes>
          <leafValues>0.2391400933265686 -0.6996361613273621</leafValues></_>
        <_>
          <internalNodes>0 -1 73 -0.1117524653673172</internalNodes>
          <leafValues>0.3250305652618408 -0.4695208668708801</leafValues></_>
        <_>
          <internalNodes>0 -1 74 -0.0002206312055932358</internalNodes>
          <leafValues>0.16958215832710266 -0.6496204137802124</leafValues></_>
        <_>
          <internalNodes>0 -1 75 -0.0032070139423012733</internalNodes>
          <leafValues>-0.6186875700950623 0.18411752581596375</leafValues></_>
        <_>
          <internalNodes>0 -1 76 0.006991269066929817</internalNodes>
          <leafValues>-0.6903036832809448 0.13259096443653107</leafValues></_>
        <_>
          <internalNodes>0 -1 77 0.002430005231872201</internalNodes>
          <leafValues>0.15906237065792084 -0.6562604308128357</leafValues></_>
        <_>
          <internalNodes>0 -1 78 0.002634342759847641</internalNodes>
          <leafValues>-0.6072871685028076 0.1363065093755722</leafValues></_>
        <_>
          <internalNodes>0 -1 79 0.08844436705112457</internalNodes>
          <leafValues>-0.3146924078464508 0.29247257113456726</leafValues></_>
        <_>
          <internalNodes>0 -1 80 0.006399583071470261</internalNodes>
          <leafValues>-0.5469128489494324 0.15222598612308502</leafValues></_>
        <_>
          <internalNodes>0 -1 81 0.014470409601926804</internalNodes>
          <leafValues>-0.5609176158905029 0.13908784091472626</leafValues></_>
        <_>
          <internalNodes>0 -1 82 0.06488020718097687</internalNodes>
          <leafValues>-0.34622785449028015 0.2410040944814682</leafValues></_>
        <_>
          <internalNodes>0 -1 83 0.0010033657308667898</internalNodes>
          <leafValues>-0.18849466741085052 0.4147307574748993</leafValues></_>
        <_>
          <internalNodes>0 -1 84 -0.0015591703122481704</internalNodes>
          <leafValues>-0.5988286137580872 0.11898712068796158</leafValues></_>
        <_>
          <internalNodes>0 -1 85 -0.005677038803696632</internalNodes>
          <leafValues>0.12548120319843292 -0.4523400664329529</leafValues></_>
        <_>
          <internalNodes>0 -1 86 -0.0054633645340800285</internalNodes>
          <leafValues>-0.6810810565948486 0.0869876965880394</leafValues></_>
        <_>
          <internalNodes>0 -1 87 0.0008000849629752338</internalNodes>
          <leafValues>-0.41956964135169983 0.12953481078147888</leafValues></_>
        <_>
          <internalNodes>0 -1 88 -0.0071104299277067184</internalNodes>
          <leafValues>-0.70595383644104 0.06715521961450577</leafValues></_>
        <_>
          <internalNodes>0 -1 89 0.0019653490744531155</internalNodes>
          <leafValues>-0.1536531299352646 0.3630693852901459</leafValues></_>
        <_>
          <internalNodes>0 -1 90 0.0032856143079698086</internalNodes>
          <leafValues>-0.4287518560886383 0.1420275866985321</leafValues></_>
        <_>
          <internalNodes>0 -1 91 -0.0006065038614906371</internalNodes>
          <leafValues>0.23044081032276154 -0.2680409550666809</leafValues></_>
        <_>
          <internalNodes>0 -1 92 -0.0010248443577438593</internalNodes>
          <leafValues>-0.5486586093902588 0.11092262715101242</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 8 -->
    <_>
      <maxWeakCount>28</maxWeakCount>
      <stageThreshold>-2.1656787395477295</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 93 0.09626320004463196</internalNodes>
          <leafValues>-0.6373204588890076 0.2640697658061981</leafValues></_>
        <_>
          <internalNodes>0 -1 94 0.22555100917816162</internalNodes>
          <leafValues>-0.674121618270874 0.24970272183418274</leafValues></_>
        <_>
          <internalNodes>0 -1 95 -0.055696357041597366</internalNodes>
          <leafValues>0.3083080053329468 -0.4923485517501831</leafValues></_>
        <_>
          <internalNodes>0 -1 96 0.008876160718500614</internalNodes>
          <leafValues>-0.6709892153739929 0.1805935651063919</leafValues></_>
        <_>
          <internalNodes>0 -1 97 0.20256030559539795</internalNodes>
          <leafValues>-0.38968726992607117 0.3393661379814148</leafValues></_>
        <_>
          <internalNodes>0 -1 98 0.0040587810799479485</internalNodes>
          <leafValues>-0.6376188397407532 0.21896882355213165</leafValues></_>
        <_>
          <internalNodes>0 -1 99 -0.004773041233420372</internalNodes>
          <leafValues>-0.7706788778305054 0.11586367338895798</leafValues></_>
        <_>
          <internalNodes>0 -1 100 0.0075746760703623295</internalNodes>
          <leafValues>-0.603637158870697 0.1611143946647644</leafValues></_>
        <_>
          <internalNodes>0 -1 101 -0.0014726684894412756</internalNodes>
          <leafValues>-0.6908541321754456 0.11310084909200668</leafValues></_>
        <_>
          <internalNodes>0 -1 102 -0.0038214668165892363</internalNodes>
          <leafValues>0.13610826432704926 -0.5962710976600647</leafValues></_>
        <_>
          <internalNodes>0 -1 103 0.08943469822406769</internalNodes>
          <leafValues>-0.3475611209869385 0.25095269083976746</leafValues></_>
        <_>
          <internalNodes>0 -1 104 0.003859908552840352</internalNodes>
          <leafValues>-0.47572287917137146 0.17397645115852356</leafValues></_>
        <_>
          <internalNodes>0 -1 105 0.0030767074786126614</internalNodes>
          <leafValues>-0.582753598690033 0.13767340779304504</leafValues></_>
        <_>
          <internalNodes>0 -1 106 -0.004229005891829729</internalNodes>
          <leafValues>-0.5825867652893066 0.13000105321407318</leafValues></_>
        <_>
          <internalNodes>0 -1 107 -0.009385763667523861</internalNodes>
          <leafValues>0.1512259691953659 -0.4800357222557068</leafValues></_>
        <_>
          <internalNodes>0 -1 108 -0.0007338218856602907</internalNodes>
          <leafValues>0.13034912943840027 -0.5806532502174377</leafValues></_>
        <_>
          <internalNodes>0 -1 109 0.01265173964202404</internalNodes>
          <leafValues>-0.5165736675262451 0.11436296254396439</leafValues></_>
        <_>
          <internalNodes>0 -1 110 -0.003063037060201168</internalNodes>
          <leafValues>-0.49925705790519714 0.1328304558992386</leafValues></_>
        <_>
          <internalNodes>0 -1 111 0.0015706190606579185</internalNodes>
          <leafValues>-0.22114232182502747 0.3390686810016632</leafValues></_>
        <_>
          <internalNodes>0 -1 112 -0.005782037042081356</internalNodes>
          <leafValues>0.12115494906902313 -0.5324010848999023</leafValues></_>
        <_>
          <internalNodes>0 -1 113 0.00022438153973780572</internalNodes>
          <leafValues>-0.18254035711288452 0.33240774273872375</leafValues></_>
        <_>
          <internalNodes>0 -1 114 0.002180535811930895</internalNodes>
          <leafValues>0.09719723463058472 -0.6418601870536804</leafValues></_>
        <_>
          <internalNodes>0 -1 115 -0.0014892475446686149</internalNodes>
          <leafValues>0.23862342536449432 -0.22893615067005157</leafValues></_>
        <_>
          <internalNodes>0 -1 116 0.003741689957678318</internalNodes>
          <leafValues>-0.21315577626228333 0.26383280754089355</leafValues></_>
        <_>
          <internalNodes>0 -1 117 -0.0008823451935313642</internalNodes>
          <leafValues>-0.4622364342212677 0.12486069649457932</leafValues></_>
        <_>
          <internalNodes>0 -1 118 -0.0014443665277212858</internalNodes>
          <leafValues>-0.44438469409942627 0.12333621084690094</leafValues></_>
        <_>
          <internalNodes>0 -1 119 -1.1351295142958406e-05</internalNodes>
          <leafValues>0.186545729637146 -0.2847661077976227</leafValues></_>
        <_>
          <internalNodes>0 -1 120 0.005321081727743149</internalNodes>
          <leafValues>-0.4046134948730469 0.12475745379924774</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 9 -->
    <_>
      <maxWeakCount>30</maxWeakCount>
      <stageThreshold>-2.024625539779663</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 121 0.0037274551577866077</internalNodes>
          <leafValues>-0.807740330696106 0.20225070416927338</leafValues></_>
        <_>
          <internalNodes>0 -1 122 0.07390742003917694</internalNodes>
          <leafValues>-0.45125868916511536 0.33585667610168457</leafValues></_>
        <_>
          <internalNodes>0 -1 123 0.23665696382522583</internalNodes>
          <leafValues>-0.578062117099762 0.2006736695766449</leafValues></_>
        <_>
          <internalNodes>0 -1 124 0.07620766758918762</internalNodes>
          <leafValues>-0.6145126223564148 0.17782069742679596</leafValues></_>
        <_>
          <internalNodes>0 -1 125 0.04270736873149872</internalNodes>
          <leafValues>-0.6910024881362915 0.16645172238349915</leafValues></_>
        <_>
          <internalNodes>0 -1 126 0.08665890991687775</internalNodes>
          <leafValues>-0.6421757340431213 0.1637716144323349</leafValues></_>
        <_>
          <internalNodes>0 -1 127 0.0062302094884216785</internalNodes>
          <leafValues>-0.24890254437923431 0.40130481123924255</leafValues></_>
        <_>
          <internalNodes>0 -1 128 0.007040047086775303</internalNodes>
          <leafValues>-0.25010818243026733 0.3834516108036041</leafValues></_>
        <_>
          <internalNodes>0 -1 129 0.049732305109500885</internalNodes>
          <leafValues>-0.4470060467720032 0.21162687242031097</leafValues></_>
        <_>
          <internalNodes>0 -1 130 0.003297505434602499</internalNodes>
          <leafValues>-0.5938257575035095 0.1615147590637207</leafValues></_>
        <_>
          <internalNodes>0 -1 131 0.0021754056215286255</internalNodes>
          <leafValues>0.1281602829694748 -0.6837303638458252</leafValues></_>
        <_>
          <internalNodes>0 -1 132 -0.04135064780712128</internalNodes>
          <leafValues>0.18263930082321167 -0.42622989416122437</leafValues></_>
        <_>
          <internalNodes>0 -1 133 0.003978039138019085</internalNodes>
          <leafValues>-0.47226881980895996 0.16388708353042603</leafValues></_>
        <_>
          <internalNodes>0 -1 134 -0.001551539171487093</internalNodes>
          <leafValues>-0.5857464075088501 0.13203547894954681</leafValues></_>
        <_>
          <internalNodes>0 -1 134 0.0024040068965405226</internalNodes>
          <leafValues>0.1411323845386505 -0.5606501698493958</leafValues></_>
        <_>
          <internalNodes>0 -1 135 -0.007265165448188782</internalNodes>
          <leafValues>-0.5683300495147705 0.1286165565252304</leafValues></_>
        <_>
          <internalNodes>0 -1 136 -0.0017928218003362417</internalNodes>
          <leafValues>0.11716417968273163 -0.5265094041824341</leafValues></_>
        <_>
          <internalNodes>0 -1 137 -0.0029031948652118444</internalNodes>
          <leafValues>0.3115067481994629 -0.21015118062496185</leafValues></_>
        <_>
          <internalNodes>0 -1 138 -0.0030317693017423153</internalNodes>
          <leafValues>-0.5184666514396667 0.12570331990718842</leafValues></_>
        <_>
          <internalNodes>0 -1 139 0.0010589020093902946</internalNodes>
          <leafValues>0.18081170320510864 -0.39068081974983215</leafValues></_>
        <_>
          <internalNodes>0 -1 140 0.0010502852965146303</internalNodes>
          <leafValues>-0.15857407450675964 0.323999285697937</leafValues></_>
        <_>
          <internalNodes>0 -1 141 -0.0011982235591858625</internalNodes>
          <leafValues>-0.3787615895271301 0.15987128019332886</leafValues></_>
        <_>
          <internalNodes>0 -1 142 0.023545239120721817</internalNodes>
          <leafValues>-0.39623257517814636 0.14865480363368988</leafValues></_>
        <_>
          <internalNodes>0 -1 143 -0.01887654885649681</internalNodes>
          <leafValues>0.09908134490251541 -0.5609453916549683</leafValues></_>
        <_>
          <internalNodes>0 -1 144 0.004175747744739056</internalNodes>
          <leafValues>-0.11203295737504959 0.485329806804657</leafValues></_>
        <_>
          <internalNodes>0 -1 145 0.00048109469935297966</internalNodes>
          <leafValues>0.13541367650032043 -0.376955509185791</leafValues></_>
        <_>
          <internalNodes>0 -1 146 0.0016719711711630225</internalNodes>
          <leafValues>-0.49414342641830444 0.09092161804437637</leafValues></_>
        <_>
          <internalNodes>0 -1 147 -0.0025740182027220726</internalNodes>
          <leafValues>0.0895116999745369 -0.5139988660812378</leafValues></_>
        <_>
          <internalNodes>0 -1 148 -0.00528171518817544</internalNodes>
          <leafValues>0.37267857789993286 -0.13457097113132477</leafValues></_>
        <_>
          <internalNodes>0 -1 149 0.0008328843396157026</internalNodes>
          <leafValues>0.11342418193817139 -0.45654502511024475</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 10 -->
    <_>
      <maxWeakCount>39</maxWeakCount>
      <stageThreshold>-2.183206796646118</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 150 0.20691591501235962</internalNodes>
          <leafValues>-0.3241746127605438 0.4195583462715149</leafValues></_>
        <_>
          <internalNodes>0 -1 151 -0.0024111755192279816</internalNodes>
          <leafValues>0.20808027684688568 -0.692902684211731</leafValues></_>
        <_>
          <internalNodes>0 -1 152 0.09681038558483124</internalNodes>
          <leafValues>-0.558681070804596 0.23375853896141052</leafValues></_>
        <_>
          <internalNodes>0 -1 153 0.008777324110269547</internalNodes>
          <leafValues>-0.6667454838752747 0.14843501150608063</leafValues></_>
        <_>
          <internalNodes>0 -1 154 -0.005686026066541672</internalNodes>
          <leafValues>-0.6800476312637329 0.14245709776878357</leafValues></_>
        <_>
          <internalNodes>0 -1 155 0.009219598025083542</internalNodes>
          <leafValues>-0.6546416878700256 0.151741161942482</leafValues></_>
        <_>
          <internalNodes>0 -1 156 0.04667985811829567</internalNodes>
          <leafValues>-0.4512782692909241 0.22668331861495972</leafValues></_>
        <_>
          <internalNodes>0 -1 157 -0.006966422311961651</internalNodes>
          <leafValues>-0.6464585065841675 0.13540685176849365</leafValues></_>
        <_>
          <internalNodes>0 -1 158 -0.08097923547029495</internalNodes>
          <leafValues>0.1620541661977768 -0.5245835185050964</leafValues></_>
        <_>
          <internalNodes>0 -1 159 -0.012637862004339695</internalNodes>
          <leafValues>0.11632069945335388 -0.7052651643753052</leafValues></_>
        <_>
          <internalNodes>0 -1 160 -0.004414140712469816</internalNodes>
          <leafValues>0.1385461688041687 -0.5177881717681885</leafValues></_>
        <_>
          <internalNodes>0 -1 161 -0.0011623671744018793</internalNodes>
          <leafValues>-0.4068748354911804 0.17029494047164917</leafValues></_>
        <_>
          <internalNodes>0 -1 162 0.015437223017215729</internalNodes>
          <leafValues>-0.3682252764701843 0.18163082003593445</leafValues></_>
        <_>
          <internalNodes>0 -1 163 0.007515439763665199</internalNodes>
          <leafValues>-0.546631932258606 0.12055874615907669</leafValues></_>
        <_>
          <internalNodes>0 -1 164 -0.003507661633193493</internalNodes>
          <leafValues>-0.6020922660827637 0.1166192963719368</leafValues></_>
        <_>
          <internalNodes>0 -1 165 -0.0022958675399422646</internalNodes>
          <leafValues>-0.5094889402389526 0.09786266833543777</leafValues></_>
        <_>
          <internalNodes>0 -1 166 -0.005033848807215691</internalNodes>
          <leafValues>0.20060984790325165 -0.3021266460418701</leafValues></_>
        <_>
          <internalNodes>0 -1 167 0.0029312875121831894</internalNodes>
          <leafValues>0.09456300735473633 -0.5780463218688965</leafValues></_>
        <_>
          <internalNodes>0 -1 168 0.02861884981393814</internalNodes>
          <leafValues>-0.28774818778038025 0.19750970602035522</leafValues></_>
        <_>
          <internalNodes>0 -1 169 0.0035428267437964678</internalNodes>
          <leafValues>-0.09178583323955536 0.5331287980079651</leafValues></_>
        <_>
          <internalNodes>0 -1 170 0.0007168134907260537</internalNodes>
          <leafValues>0.13163810968399048 -0.37111470103263855</leafValues></_>
        <_>
          <internalNodes>0 -1 171 0.10712665319442749</internalNodes>
          <leafValues>-0.2047303020954132 0.21021069586277008</leafValues></_>
        <_>
          <internalNodes>0 -1 172 -0.004923454485833645</internalNodes>
          <leafValues>0.08587120473384857 -0.501086950302124</leafValues></_>
        <_>
          <internalNodes>0 -1 173 -0.001994154881685972</internalNodes>
          <leafValues>0.19484898447990417 -0.2278708666563034</leafValues></_>
        <_>
          <internalNodes>0 -1 174 -0.002145696897059679</internalNodes>
          <leafValues>-0.5279600620269775 0.09036736190319061</leafValues></_>
        <_>
          <internalNodes>0 -1 174 0.001799920340999961</internalNodes>
          <leafValues>0.0933663472533226 -0.45282959938049316</leafValues></_>
        <_>
          <internalNodes>0 -1 175 -0.027155213057994843</internalNodes>
          <leafValues>-0.6488573551177979 0.06035632640123367</leafValues></_>
        <_>
          <internalNodes>0 -1 176 -0.0008986931061372161</internalNodes>
          <leafValues>0.18125487864017487 -0.2323235422372818</leafValues></_>
        <_>
          <internalNodes>0 -1 177 0.06123749911785126</internalNodes>
          <leafValues>-0.3015928268432617 0.1432553082704544</leafValues></_>
        <_>
          <internalNodes>0 -1 178 0.001714157173410058</internalNodes>
          <leafValues>-0.05347178131341934 0.7795372009277344</leafValues></_>
        <_>
          <internalNodes>0 -1 179 -0.01584647037088871</internalNodes>
          <leafValues>-0.6052836775779724 0.07697419822216034</leafValues></_>
        <_>
          <internalNodes>0 -1 180 -0.0005833299364894629</internalNodes>
          <leafValues>0.23968982696533203 -0.1626417636871338</leafValues></_>
        <_>
          <internalNodes>0 -1 181 0.0024343938566744328</internalNodes>
          <leafValues>-0.11029782146215439 0.3590346872806549</leafValues></_>
        <_>
          <internalNodes>0 -1 182 0.010455030016601086</internalNodes>
          <leafValues>-0.3992249369621277 0.1172301322221756</leafValues></_>
        <_>
          <internalNodes>0 -1 183 -0.0026593287475407124</internalNodes>
          <leafValues>-0.5028048753738403 0.08849180489778519</leafValues></_>
        <_>
          <internalNodes>0 -1 184 -0.0022638426162302494</internalNodes>
          <leafValues>0.09377942979335785 -0.41204991936683655</leafValues></_>
        <_>
          <internalNodes>0 -1 185 -0.002902562730014324</internalNodes>
          <leafValues>-0.7095029950141907 0.05433887988328934</leafValues></_>
        <_>
          <internalNodes>0 -1 186 -0.0023755929432809353</internalNodes>
          <leafValues>0.24095556139945984 -0.19850656390190125</leafValues></_>
        <_>
          <internalNodes>0 -1 187 0.022045627236366272</internalNodes>
          <leafValues>-0.18356962502002716 0.21664495766162872</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 11 -->
    <_>
      <maxWeakCount>41</maxWeakCount>
      <stageThreshold>-1.9350134134292603</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 188 0.0030222840141505003</internalNodes>
          <leafValues>-0.7393374443054199 0.19658209383487701</leafValues></_>
        <_>
          <internalNodes>0 -1 189 0.0031112455762922764</internalNodes>
          <leafValues>-0.6326705813407898 0.15905499458312988</leafValues></_>
        <_>
          <internalNodes>0 -1 190 0.17915791273117065</internalNodes>
          <leafValues>-0.5496655106544495 0.2175605148077011</leafValues></_>
        <_>
          <internalNodes>0 -1 191 0.06878349184989929</internalNodes>
          <leafValues>-0.4629173278808594 0.24947406351566315</leafValues></_>
        <_>
          <internalNodes>0 -1 192 0.17669913172721863</internalNodes>
          <leafValues>-0.6807756423950195 0.12773853540420532</leafValues></_>
        <_>
          <internalNodes>0 -1 193 0.054612431675195694</internalNodes>
          <leafValues>-0.4156196415424347 0.17508192360401154</leafValues></_>
        <_>
          <internalNodes>0 -1 194 -0.005509411916136742</internalNodes>
          <leafValues>-0.7196786999702454 0.1217174157500267</leafValues></_>
        <_>
          <internalNodes>0 -1 195 0.005422146059572697</internalNodes>
          <leafValues>-0.41328439116477966 0.18563489615917206</leafValues></_>
        <_>
          <internalNodes>0 -1 196 0.0007382745388895273</internalNodes>
          <leafValues>0.1504475325345993 -0.452467143535614</leafValues></_>
        <_>
          <internalNodes>0 -1 197 -0.0011387262493371964</internalNodes>
          <leafValues>-0.6376538276672363 0.11158940941095352</leafValues></_>
        <_>
          <internalNodes>0 -1 198 -0.023391416296362877</internalNodes>
          <leafValues>0.11455808579921722 -0.5030791759490967</leafValues></_>
        <_>
          <internalNodes>0 -1 199 0.0063795181922614574</internalNodes>
          <leafValues>-0.3792600929737091 0.14913348853588104</leafValues></_>
        <_>
          <internalNodes>0 -1 200 0.09176291525363922</internalNodes>
          <leafValues>-0.36171412467956543 0.16559730470180511</leafValues></_>
        <_>
          <internalNodes>0 -1 201 -0.001322547672316432</internalNodes>
          <leafValues>0.2489691972732544 -0.22727830708026886</leafValues></_>
        <_>
          <internalNodes>0 -1 202 -0.0015177521854639053</internalNodes>
          <leafValues>0.07431460916996002 -0.7335231304168701</leafValues></_>
        <_>
          <internalNodes>0 -1 203 0.002889608731493354</internalNodes>
          <leafValues>0.101348876953125 -0.5124830007553101</leafValues></_>
        <_>
          <internalNodes>0 -1 204 -0.016339939087629318</internalNodes>
          <leafValues>0.09771592170000076 -0.5978866815567017</leafValues></_>
        <_>
          <internalNodes>0 -1 205 0.0015035420656204224</internalNodes>
          <leafValues>-0.16302037239074707 0.3128041625022888</leafValues></_>
        <_>
          <internalNodes>0 -1 206 0.06556764990091324</internalNodes>
          <leafValues>-0.24370567500591278 0.21629971265792847</leafValues></_>
        <_>
          <internalNodes>0 -1 197 0.0007759358850307763</internalNodes>
          <leafValues>0.10997582972049713 -0.4793093502521515</leafValues></_>
        <_>
          <internalNodes>0 -1 207 0.00700770691037178</internalNodes>
          <leafValues>-0.2984772026538849 0.13254065811634064</leafValues></_>
        <_>
          <internalNodes>0 -1 208 0.0008228501537814736</internalNodes>
          <leafValues>-0.1536814421415329 0.30663156509399414</leafValues></_>
        <_>
          <internalNodes>0 -1 209 -0.0032682856544852257</internalNodes>
          <leafValues>-0.4540300965309143 0.100165456533432</leafValues></_>
        <_>
          <internalNodes>0 -1 210 -0.002578236162662506</internalNodes>
          <leafValues>-0.43857598304748535 0.07975392043590546</leafValues></_>
        <_>
          <internalNodes>0 -1 211 0.0014812721638008952</internalNodes>
          <leafValues>-0.1664212942123413 0.23038730025291443</leafValues></_>
        <_>
          <internalNodes>0 -1 212 0.0074555594474077225</internalNodes>
          <leafValues>-0.45080500841140747 0.08618856966495514</leafValues></_>
        <_>
          <internalNodes>0 -1 213 -0.0018067224882543087</internalNodes>
          <leafValues>-0.5763282775878906 0.062117625027894974</leafValues></_>
        <_>
          <internalNodes>0 -1 214 0.002755088498815894</internalNodes>
          <leafValues>-0.2606184482574463 0.14655667543411255</leafValues></_>
        <_>
          <internalNodes>0 -1 215 -0.0010087836999446154</internalNodes>
          <leafValues>0.16141436994075775 -0.22552980482578278</leafValues></_>
        <_>
          <internalNodes>0 -1 216 -0.01208091713488102</internalNodes>
          <leafValues>-0.5539986491203308 0.0683535560965538</leafValues></_>
        <_>
          <internalNodes>0 -1 217 -0.0013977524358779192</internalNodes>
          <leafValues>-0.3700099289417267 0.09112635254859924</leafValues></_>
        <_>
          <internalNodes>0 -1 218 -0.03928103297948837</internalNodes>
          <leafValues>-0.7413694858551025 0.04711093753576279</leafValues></_>
        <_>
          <internalNodes>0 -1 219 -0.016300879418849945</internalNodes>
          <leafValues>-0.5685017108917236 0.051534876227378845</leafValues></_>
        <_>
          <internalNodes>0 -1 220 0.0041518304497003555</internalNodes>
          <leafValues>0.062290024012327194 -0.4676617980003357</leafValues></_>
        <_>
          <internalNodes>0 -1 221 0.007504202425479889</internalNodes>
          <leafValues>-0.3523171544075012 0.09261784702539444</leafValues></_>
        <_>
          <internalNodes>0 -1 222 -0.0008095904486253858</internalNodes>
          <leafValues>-0.3946300148963928 0.08432966470718384</leafValues></_>
        <_>
          <internalNodes>0 -1 223 0.014219249598681927</internalNodes>
          <leafValues>-0.2986209988594055 0.10825862735509872</leafValues></_>
        <_>
          <internalNodes>0 -1 224 -1.8296505004400387e-05</internalNodes>
          <leafValues>0.1069924384355545 -0.3294161260128021</leafValues></_>
        <_>
          <internalNodes>0 -1 225 -0.0015199820045381784</internalNodes>
          <leafValues>0.30005496740341187 -0.13194885849952698</leafValues></_>
        <_>
          <internalNodes>0 -1 213 0.001039976952597499</internalNodes>
          <leafValues>0.10024157166481018 -0.36333000659942627</leafValues></_>
        <_>
          <internalNodes>0 -1 226 0.002438784809783101</internalNodes>
          <leafValues>-0.1688845008611679 0.21088388562202454</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 12 -->
    <_>
      <maxWeakCount>45</maxWeakCount>
      <stageThreshold>-1.9777501821517944</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 227 -0.006839288864284754</internalNodes>
          <leafValues>0.20345722138881683 -0.5313769578933716</leafValues></_>
        <_>
          <internalNodes>0 -1 228 0.06992414593696594</internalNodes>
          <leafValues>-0.6687379479408264 0.17911002039909363</leafValues></_>
        <_>
          <internalNodes>0 -1 229 0.0014343755319714546</internalNodes>
          <leafValues>0.11944843828678131 -0.6506769061088562</leafValues></_>
        <_>
          <internalNodes>0 -1 229 -0.0018961867317557335</internalNodes>
          <leafValues>-0.7801936268806458 0.11126112192869186</leafValues></_>
        <_>
          <internalNodes>0 -1 230 0.0007129616569727659</internalNodes>
          <leafValues>-0.4748725891113281 0.14190936088562012</leafValues></_>
        <_>
          <internalNodes>0 -1 231 -0.03971434384584427</internalNodes>
          <leafValues>0.13713645935058594 -0.5441271066665649</leafValues></_>
        <_>
          <internalNodes>0 -1 232 0.0011944252764806151</internalNodes>
          <leafValues>-0.6158364415168762 0.1021360531449318</leafValues></_>
        <_>
          <internalNodes>0 -1 233 -0.004377311561256647</internalNodes>
          <leafValues>0.11400555819272995 -0.5524677038192749</leafValues></_>
        <_>
          <internalNodes>0 -1 234 -0.000959938857704401</internalNodes>
          <leafValues>-0.6537341475486755 0.09238559007644653</leafValues></_>
        <_>
          <internalNodes>0 -1 234 0.0010211070766672492</internalNodes>
          <leafValues>0.0984489768743515 -0.6188467741012573</leafValues></_>
        <_>
          <internalNodes>0 -1 235 0.0075940657407045364</internalNodes>
          <leafValues>-0.2320987582206726 0.2657783627510071</leafValues></_>
        <_>
          <internalNodes>0 -1 236 -0.003773014759644866</internalNodes>
          <leafValues>-0.5789472460746765 0.11333603411912918</leafValues></_>
        <_>
          <internalNodes>0 -1 237 -0.005006404593586922</internalNodes>
          <leafValues>0.11714060604572296 -0.45681193470954895</leafValues></_>
        <_>
          <internalNodes>0 -1 238 0.008300009183585644</internalNodes>
          <leafValues>-0.47178733348846436 0.12971968948841095</leafValues></_>
        <_>
          <internalNodes>0 -1 239 0.03541502729058266</internalNodes>
          <leafValues>-0.2145462930202484 0.24241681396961212</leafValues></_>
        <_>
          <internalNodes>0 -1 240 0.000593289383687079</internalNodes>
          <leafValues>-0.4419557452201843 0.10068665444850922</leafValues></_>
        <_>
          <internalNodes>0 -1 241 -0.002224365249276161</internalNodes>
          <leafValues>0.2225905954837799 -0.2260156273841858</leafValues></_>
        <_>
          <internalNodes>0 -1 242 0.0010342324385419488</internalNodes>
          <leafValues>-0.18949218094348907 0.2653612494468689</leafValues></_>
        <_>
          <internalNodes>0 -1 243 0.2409687340259552</internalNodes>
          <leafValues>-0.1201009675860405 0.384291410446167</leafValues></_>
        <_>
          <internalNodes>0 -1 244 0.010580813512206078</internalNodes>
          <leafValues>-0.4685327708721161 0.10648805648088455</leafValues></_>
        <_>
          <internalNodes>0 -1 245 -0.0031438858713954687</internalNodes>
          <leafValues>-0.43627819418907166 0.10120966285467148</leafValues></_>
        <_>
          <internalNodes>0 -1 246 -0.0010134815238416195</internalNodes>
          <leafValues>0.22133882343769073 -0.19208139181137085</leafValues></_>
        <_>
          <internalNodes>0 -1 247 -0.005879989825189114</internalNodes>
          <leafValues>0.13315720856189728 -0.3477359712123871</leafValues></_>
        <_>
          <internalNodes>0 -1 248 0.011201608926057816</internalNodes>
          <leafValues>-0.2571151554584503 0.18011696636676788</leafValues></_>
        <_>
          <internalNodes>0 -1 249 0.0004970509326085448</internalNodes>
          <leafValues>-0.42384085059165955 0.09952300786972046</leafValues></_>
        <_>
          <internalNodes>0 -1 250 -0.006197248585522175</internalNodes>
          <leafValues>0.06716859340667725 -0.5830823183059692</leafValues></_>
        <_>
          <internalNodes>0 -1 251 0.0007715732208453119</internalNodes>
          <leafValues>-0.18859487771987915 0.25916779041290283</leafValues></_>
        <_>
          <internalNodes>0 -1 252 -0.0007802663603797555</internalNodes>
          <leafValues>-0.3312531113624573 0.12049312889575958</leafValues></_>
        <_>
          <internalNodes>0 -1 253 -0.00010631589975673705</internalNodes>
          <leafValues>0.12359236180782318 -0.32591500878334045</leafValues></_>
        <_>
          <internalNodes>0 -1 254 0.006326982751488686</internalNodes>
          <leafValues>-0.4357459545135498 0.09328790009021759</leafValues></_>
        <_>
          <internalNodes>0 -1 255 -0.004083267413079739</internalNodes>
          <leafValues>0.11092053353786469 -0.3405119478702545</leafValues></_>
        <_>
          <internalNodes>0 -1 256 -0.0012107181828469038</internalNodes>
          <leafValues>-0.40230637788772583 0.09971995651721954</leafValues></_>
        <_>
          <internalNodes>0 -1 257 -0.013012927025556564</internalNodes>
          <leafValues>-0.39531102776527405 0.08744409680366516</leafValues></_>
        <_>
          <internalNodes>0 -1 258 0.0008574443636462092</internalNodes>
          <leafValues>-0.1164676770567894 0.3362385928630829</leafValues></_>
        <_>
          <internalNodes>0 -1 259 -0.0024414744693785906</internalNodes>
          <leafValues>0.22795963287353516 -0.16780860722064972</leafValues></_>
        <_>
          <internalNodes>0 -1 260 0.17903724312782288</internalNodes>
          <leafValues>0.04658285528421402 -0.7903734445571899</leafValues></_>
        <_>
          <internalNodes>0 -1 258 -0.0015541205648332834</internalNodes>
          <leafValues>0.37603628635406494 -0.10479958355426788</leafValues></_>
        <_>
          <internalNodes>0 -1 261 -0.0008968773181550205</internalNodes>
          <leafValues>0.22427363693714142 -0.1614193171262741</leafValues></_>
        <_>
          <internalNodes>0 -1 262 0.0016104686073958874</internalNodes>
          <leafValues>0.06875194609165192 -0.5498576164245605</leafValues></_>
        <_>
          <internalNodes>0 -1 263 0.0023791170679032803</internalNodes>
          <leafValues>0.11135769635438919 -0.301013708114624</leafValues></_>
        <_>
          <internalNodes>0 -1 264 0.000516817788593471</internalNodes>
          <leafValues>0.10053321719169617 -0.3343522250652313</leafValues></_>
        <_>
          <internalNodes>0 -1 265 0.036001257598400116</internalNodes>
          <leafValues>-0.359843909740448 0.10175918787717819</leafValues></_>
        <_>
          <internalNodes>0 -1 266 0.0068843774497509</internalNodes>
          <leafValues>-0.06065928190946579 0.6478787064552307</leafValues></_>
        <_>
          <internalNodes>0 -1 267 -0.0014658882282674313</internalNodes>
          <leafValues>0.09490680694580078 -0.3561270236968994</leafValues></_>
        <_>
          <internalNodes>0 -1 268 0.0009763684938661754</internalNodes>
          <leafValues>-0.1593400537967682 0.21354489028453827</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 13 -->
    <_>
      <maxWeakCount>69</maxWeakCount>
      <stageThreshold>-2.2157609462738037</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 269 -0.005233023315668106</internalNodes>
          <leafValues>0.13749749958515167 -0.6966633200645447</leafValues></_>
        <_>
          <internalNodes>0 -1 270 0.31178152561187744</internalNodes>
          <leafValues>-0.6799381971359253 0.15592825412750244</leafValues></_>
        <_>
          <internalNodes>0 -1 271 0.13130857050418854</internalNodes>
          <leafValues>-0.4615864157676697 0.16621284186840057</leafValues></_>
        <_>
          <internalNodes>0 -1 272 -0.0023363656364381313</internalNodes>
          <leafValues>-0.6771287322044373 0.10614292323589325</leafValues></_>
        <_>
          <internalNodes>0 -1 273 0.003318476490676403</internalNodes>
          <leafValues>-0.5439044833183289 0.11731420457363129</leafValues></_>
        <_>
          <internalNodes>0 -1 274 0.06656347960233688</internalNodes>
          <leafValues>-0.511577844619751 0.13903112709522247</leafValues></_>
        <_>
          <internalNodes>0 -1 275 -0.0021607757080346346</internalNodes>
          <leafValues>-0.5138201713562012 0.11483290046453476</leafValues></_>
        <_>
          <internalNodes>0 -1 276 -0.017142871394753456</internalNodes>
          <leafValues>0.12419722974300385 -0.6318385004997253</leafValues></_>
        <_>
          <internalNodes>0 -1 277 -0.0033351934980601072</internalNodes>
          <leafValues>-0.6440491676330566 0.08469542860984802</leafValues></_>
        <_>
          <internalNodes>0 -1 278 -0.003372771665453911</internalNodes>
          <leafValues>0.1144469678401947 -0.4725867211818695</leafValues></_>
        <_>
          <internalNodes>0 -1 279 0.015108310617506504</internalNodes>
          <leafValues>-0.2956101894378662 0.18763838708400726</leafValues></_>
        <_>
          <internalNodes>0 -1 277 0.0020476600620895624</internalNodes>
          <leafValues>0.17285388708114624 -0.286581426858902</leafValues></_>
        <_>
          <internalNodes>0 -1 280 0.006840713322162628</internalNodes>
          <leafValues>-0.24784532189369202 0.19642631709575653</leafValues></_>
        <_>
          <internalNodes>0 -1 281 0.007454688660800457</internalNodes>
          <leafValues>-0.5151520371437073 0.10105102509260178</leafValues></_>
        <_>
          <internalNodes>0 -1 282 -0.0009675775654613972</internalNodes>
          <leafValues>-0.515701174736023 0.08430895209312439</leafValues></_>
        <_>
          <internalNodes>0 -1 283 -0.0018710538279265165</internalNodes>
          <leafValues>0.19759570062160492 -0.2202562689781189</leafValues></_>
        <_>
          <internalNodes>0 -1 284 0.006410699803382158</internalNodes>
          <leafValues>-0.4416593611240387 0.09185951948165894</leafValues></_>
        <_>
          <internalNodes>0 -1 285 0.0053693149238824844</internalNodes>
          <leafValues>-0.47980156540870667 0.08756343275308609</leafValues></_>
        <_>
          <internalNodes>0 -1 286 0.002830865327268839</internalNodes>
          <leafValues>0.07855494320392609 -0.4716751277446747</leafValues></_>
        <_>
          <internalNodes>0 -1 287 0.009846735745668411</internalNodes>
          <leafValues>-0.23101726174354553 0.17351727187633514</leafValues></_>
        <_>
          <internalNodes>0 -1 288 0.0007235301891341805</internalNodes>
          <leafValues>-0.24207772314548492 0.18044036626815796</leafValues></_>
        <_>
          <internalNodes>0 -1 289 -0.00020750485418830067</internalNodes>
          <leafValues>0.22858890891075134 -0.17452095448970795</leafValues></_>
        <_>
          <internalNodes>0 -1 289 0.001300376607105136</internalNodes>
          <leafValues>-0.07329492270946503 0.6640845537185669</leafValues></_>
        <_>
          <internalNodes>0 -1 290 -0.001835728995501995</internalNodes>
          <leafValues>-0.30620482563972473 0.1270741969347</leafValues></_>
        <_>
          <internalNodes>0 -1 291 0.23891280591487885</internalNodes>
          <leafValues>0.054578885436058044 -0.6195437908172607</leafValues></_>
        <_>
          <internalNodes>0 -1 292 -0.0004314360558055341</internalNodes>
          <leafValues>0.04877094924449921 -0.561964213848114</leafValues></_>
        <_>
          <internalNodes>0 -1 293 0.00044876057654619217</internalNodes>
          <leafValues>-0.1435311883687973 0.22650249302387238</leafValues></_>
        <_>
          <internalNodes>0 -1 294 -0.004773975349962711</internalNodes>
          <leafValues>0.07921513170003891 -0.4254527986049652</leafValues></_>
        <_>
          <internalNodes>0 -1 295 -0.0006250223377719522</internalNodes>
          <leafValues>0.16327786445617676 -0.19705593585968018</leafValues></_>
        <_>
          <internalNodes>0 -1 296 -0.0014092117780819535</internalNodes>
          <leafValues>-0.4113020598888397 0.07798254489898682</leafValues></_>
        <_>
          <internalNodes>0 -1 297 0.0016868626698851585</internalNodes>
          <leafValues>-0.12627951800823212 0.28677165508270264</leafValues></_>
        <_>
          <internalNodes>0 -1 298 0.0037208320572972298</internalNodes>
          <leafValues>0.05841464549303055 -0.5714282989501953</leafValues></_>
        <_>
          <internalNodes>0 -1 299 -0.021483803167939186</internalNodes>
          <leafValues>-0.5617291927337646 0.047357529401779175</leafValues></_>
        <_>
          <internalNodes>0 -1 300 0.0010032872669398785</internalNodes>
          <leafValues>-0.2492171823978424 0.11378412693738937</leafValues></_>
        <_>
          <internalNodes>0 -1 275 0.002346490975469351</internalNodes>
          <leafValues>0.07728403806686401 -0.4292551577091217</leafValues></_>
        <_>
          <internalNodes>0 -1 301 0.005638333037495613</internalNodes>
          <leafValues>0.05177425220608711 -0.5168017148971558</leafValues></_>
        <_>
          <internalNodes>0 -1 302 -0.0007404549978673458</internalNodes>
          <leafValues>0.19058014452457428 -0.14874482154846191</leafValues></_>
        <_>
          <internalNodes>0 -1 303 0.0014622383750975132</internalNodes>
          <leafValues>-0.07179437577724457 0.409015953540802</leafValues></_>
        <_>
          <internalNodes>0 -1 304 0.003541182726621628</internalNodes>
          <leafValues>-0.07514365762472153 0.3651762902736664</leafValues></_>
        <_>
          <internalNodes>0 -1 305 -0.0016871257685124874</internalNodes>
          <leafValues>0.08090446889400482 -0.4069537818431854</leafValues></_>
        <_>
          <internalNodes>0 -1 306 0.0017089404864236712</internalNodes>
          <leafValues>0.0596238374710083 -0.46161261200904846</leafValues></_>
        <_>
          <internalNodes>0 -1 307 -0.004301377572119236</internalNodes>
          <leafValues>0.07987864315509796 -0.3472294211387634</leafValues></_>
        <_>
          <internalNodes>0 -1 308 0.11138968914747238</internalNodes>
          <leafValues>-0.0740332305431366 0.385431706905365</leafValues></_>
        <_>
          <internalNodes>0 -1 309 -0.0016123440582305193</internalNodes>
          <leafValues>-0.35847344994544983 0.09949642419815063</leafValues></_>
        <_>
          <internalNodes>0 -1 310 0.09657780826091766</internalNodes>
          <leafValues>-0.22830219566822052 0.15268705785274506</leafValues></_>
        <_>
          <internalNodes>0 -1 311 0.006683658808469772</internalNodes>
          <leafValues>-0.4138748347759247 0.05732950568199158</leafValues></_>
        <_>
          <internalNodes>0 -1 312 0.007996326312422752</internalNodes>
          <leafValues>-0.07572232931852341 0.36957690119743347</leafValues></_>
        <_>
          <internalNodes>0 -1 313 0.0074284980073571205</internalNodes>
          <leafValues>-0.071672223508358 0.4005720615386963</leafValues></_>
        <_>
          <internalNodes>0 -1 314 0.0005346831167116761</internalNodes>
          <leafValues>-0.2703206539154053 0.10614372044801712</leafValues></_>
        <_>
          <internalNodes>0 -1 315 -0.0004245863819960505</internalNodes>
          <leafValues>-0.2874763011932373 0.08260934054851532</leafValues></_>
        <_>
          <internalNodes>0 -1 316 0.0010904474183917046</internalNodes>
          <leafValues>0.04934248700737953 -0.5563023686408997</leafValues></_>
        <_>
          <internalNodes>0 -1 317 0.005626289639621973</internalNodes>
          <leafValues>-0.3338627219200134 0.07446443289518356</leafValues></_>
        <_>
          <internalNodes>0 -1 318 -0.00036400571116246283</internalNodes>
          <leafValues>0.3771936595439911 -0.07528290897607803</leafValues></_>
        <_>
          <internalNodes>0 -1 319 -0.00046285439748317003</internalNodes>
          <leafValues>0.18076887726783752 -0.1548808366060257</leafValues></_>
        <_>
          <internalNodes>0 -1 320 -0.1376384198665619</internalNodes>
          <leafValues>0.555751621723175 -0.04870297387242317</leafValues></_>
        <_>
          <internalNodes>0 -1 321 0.36434710025787354</internalNodes>
          <leafValues>-0.05455921217799187 0.47370263934135437</leafValues></_>
        <_>
          <internalNodes>0 -1 322 0.00025286024902015924</internalNodes>
          <leafValues>-0.1599140465259552 0.19430391490459442</leafValues></_>
        <_>
          <internalNodes>0 -1 323 0.005969623569399118</internalNodes>
          <leafValues>-0.14120633900165558 0.1996089071035385</leafValues></_>
        <_>
          <internalNodes>0 -1 324 -0.0018881852738559246</internalNodes>
          <leafValues>-0.3435864746570587 0.09736748784780502</leafValues></_>
        <_>
          <internalNodes>0 -1 325 -0.0030836183577775955</internalNodes>
          <leafValues>-0.371415913105011 0.06244350224733353</leafValues></_>
        <_>
          <internalNodes>0 -1 326 0.0005936580710113049</internalNodes>
          <leafValues>-0.09156841784715652 0.26347604393959045</leafValues></_>
        <_>
          <internalNodes>0 -1 327 0.008467847481369972</internalNodes>
          <leafValues>-0.3573451340198517 0.0767592266201973</leafValues></_>
        <_>
          <internalNodes>0 -1 328 -0.00029841289506293833</internalNodes>
          <leafValues>0.25886431336402893 -0.09939505159854889</leafValues></_>
        <_>
          <internalNodes>0 -1 329 -0.0010735377436503768</internalNodes>
          <leafValues>-0.345043808221817 0.07129067927598953</leafValues></_>
        <_>
          <internalNodes>0 -1 330 -0.0024606725201010704</internalNodes>
          <leafValues>0.22522471845149994 -0.10720959305763245</leafValues></_>
        <_>
          <internalNodes>0 -1 331 -0.0016022291965782642</internalNodes>
          <leafValues>0.05764491856098175 -0.4676744043827057</leafValues></_>
        <_>
          <internalNodes>0 -1 332 0.0023914105258882046</internalNodes>
          <leafValues>-0.12140913307666779 0.20825058221817017</leafValues></_>
        <_>
          <internalNodes>0 -1 333 0.00025237398222088814</internalNodes>
          <leafValues>0.0852975994348526 -0.3222101032733917</leafValues></_>
        <_>
          <internalNodes>0 -1 334 0.004849686287343502</internalNodes>
          <leafValues>0.031154870986938477 -0.7471801042556763</leafValues></_>
      </weakClassifiers></_>
  </stages>
  <features>
    <_>
      <rects>
        <_>3 16 18 8 -1.0</_>
        <_>3 20 18 4 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>6 0 16 8 -1.0</_>
        <_>6 4 16 4 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>8 9 7 6 -1.0</_>
        <_>8 11 7 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>16 2 8 22 -1.0</_>
        <_>20 2 4 22 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>1 11 12 3 -1.0</_>
        <_>5 12 4 1 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>12 11 4 3 -1.0</_>
        <_>14 11 2 3 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 1 6 20 -1.0</_>
        <_>3 1 3 20 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 12 24 12 -1.0</_>
        <_>8 16 8 4 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>4 1 15 12 -1.0</_>
        <_>9 5 5 4 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 8 6 7 -1.0</_>
        <_>11 8 2 7 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>2 14 18 10 -1.0</_>
        <_>2 19 18 5 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>1 0 19 6 -1.0</_>
        <_>1 3 19 3 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 10 2 8 -1.0</_>
        <_>11 14 2 4 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 2 8 19 -1.0</_>
        <_>4 2 4 19 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>16 1 8 14 -1.0</_>
        <_>20 1 4 14 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>18 3 6 15 -1.0</_>
        <_>21 3 3 15 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 8 2 4 -1.0</_>
        <_>11 10 2 2 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 5 8 15 -1.0</_>
        <_>4 5 4 15 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 12 5 6 -1.0</_>
        <_>9 14 5 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>6 18 12 6 -1.0</_>
        <_>6 21 12 3 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>4 0 7 10 -1.0</_>
        <_>4 5 7 5 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>6 8 6 14 -1.0</_>
        <_>6 8 3 7 2.0</_>
        <_>9 15 3 7 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 5 12 18 -1.0</_>
        <_>15 11 4 6 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>4 7 9 8 -1.0</_>
        <_>7 7 3 8 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>5 0 18 15 -1.0</_>
        <_>11 5 6 5 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>7 9 6 5 -1.0</_>
        <_>10 9 3 5 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>16 0 6 24 -1.0</_>
        <_>18 8 2 8 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 10 21 12 -1.0</_>
        <_>7 14 7 4 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>12 7 6 9 -1.0</_>
        <_>14 7 2 9 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 4 10 4 -1.0</_>
        <_>5 4 5 4 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 4 12 19 -1.0</_>
        <_>15 4 4 19 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 11 5 12 -1.0</_>
        <_>9 15 5 4 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>3 0 6 24 -1.0</_>
        <_>3 8 6 8 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 9 4 6 -1.0</_>
        <_>11 11 4 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>4 0 20 6 -1.0</_>
        <_>4 3 20 3 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 10 6 9 -1.0</_>
        <_>11 10 2 9 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 17 24 6 -1.0</_>
        <_>0 20 24 3 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>16 4 8 18 -1.0</_>
        <_>20 4 4 18 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 6 11 6 -1.0</_>
        <_>10 8 11 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 15 21 2 -1.0</_>
        <_>7 15 7 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>8 8 5 4 -1.0</_>
        <_>8 10 5 2 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 3 12 15 -1.0</_>
        <_>4 8 4 5 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 9 6 10 -1.0</_>
        <_>11 9 3 5 2.0</_>
        <_>14 14 3 5 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 9 15 15 -1.0</_>
        <_>14 14 5 5 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>8 7 1 6 -1.0</_>
        <_>8 10 1 3 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>8 1 12 12 -1.0</_>
        <_>12 5 4 4 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>15 6 7 12 -1.0</_>
        <_>15 10 7 4 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>8 17 8 6 -1.0</_>
        <_>8 19 8 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 12 11 6 -1.0</_>
        <_>10 14 11 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 4 15 6 -1.0</_>
        <_>5 6 5 2 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 1 8 21 -1.0</_>
        <_>4 1 4 21 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 7 8 6 -1.0</_>
        <_>10 7 4 3 2.0</_>
        <_>14 10 4 3 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 1 12 12 -1.0</_>
        <_>15 5 4 4 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 15 24 6 -1.0</_>
        <_>8 15 8 6 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>7 11 6 2 -1.0</_>
        <_>10 11 3 2 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 0 15 24 -1.0</_>
        <_>14 8 5 8 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>6 11 11 12 -1.0</_>
        <_>6 15 11 4 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>1 2 18 12 -1.0</_>
        <_>7 6 6 4 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>4 12 10 6 -1.0</_>
        <_>4 14 10 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>18 4 6 16 -1.0</_>
        <_>21 4 3 16 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>6 1 8 14 -1.0</_>
        <_>6 1 4 7 2.0</_>
        <_>10 8 4 7 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>7 0 10 4 -1.0</_>
        <_>7 2 10 2 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 4 6 9 -1.0</_>
        <_>11 4 2 9 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>3 19 19 4 -1.0</_>
        <_>3 21 19 2 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>13 7 6 9 -1.0</_>
        <_>15 10 2 3 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>6 9 10 6 -1.0</_>
        <_>6 11 10 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>5 2 1 21 -1.0</_>
        <_>5 9 1 7 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>17 11 1 4 -1.0</_>
        <_>17 13 1 2 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 7 3 6 -1.0</_>
        <_>11 10 3 3 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 6 6 14 -1.0</_>
        <_>3 6 3 14 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 0 21 10 -1.0</_>
        <_>0 5 21 5 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>7 10 6 8 -1.0</_>
        <_>7 10 3 4 2.0</_>
        <_>10 14 3 4 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>3 16 16 8 -1.0</_>
        <_>3 20 16 4 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>16 2 8 21 -1.0</_>
        <_>20 2 4 21 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 7 6 15 -1.0</_>
        <_>11 7 2 15 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>5 7 12 2 -1.0</_>
        <_>9 7 4 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 10 9 9 -1.0</_>
        <_>14 13 3 3 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 15 8 1 -1.0</_>
        <_>14 15 4 1 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 11 8 2 -1.0</_>
        <_>15 11 4 2 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>4 17 18 6 -1.0</_>
        <_>10 19 6 2 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>15 0 3 18 -1.0</_>
        <_>15 6 3 6 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>3 9 9 9 -1.0</_>
        <_>6 12 3 3 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>4 0 9 12 -1.0</_>
        <_>7 4 3 4 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 9 5 3 -1.0</_>
        <_>9 10 5 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>7 15 4 2 -1.0</_>
        <_>9 15 2 2 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>7 10 9 8 -1.0</_>
        <_>10 10 3 8 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 20 4 4 -1.0</_>
        <_>2 20 2 4 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>16 10 2 12 -1.0</_>
        <_>16 14 2 4 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 0 6 2 -1.0</_>
        <_>3 0 3 2 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>20 8 3 9 -1.0</_>
        <_>21 8 1 9 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>5 4 15 3 -1.0</_>
        <_>10 5 5 1 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>1 21 11 3 -1.0</_>
        <_>1 22 11 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>15 7 1 4 -1.0</_>
        <_>15 9 1 2 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>3 0 17 15 -1.0</_>
        <_>3 5 17 5 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 9 18 15 -1.0</_>
        <_>6 14 6 5 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>18 5 6 16 -1.0</_>
        <_>21 5 3 16 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>4 8 9 6 -1.0</_>
        <_>7 8 3 6 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 1 9 21 -1.0</_>
        <_>3 8 3 7 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>12 7 6 10 -1.0</_>
        <_>14 7 2 10 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>7 13 12 6 -1.0</_>
        <_>11 15 4 2 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 7 10 6 -1.0</_>
        <_>11 7 5 3 2.0</_>
        <_>16 10 5 3 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>16 8 1 12 -1.0</_>
        <_>16 12 1 4 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>7 10 6 7 -1.0</_>
        <_>10 10 3 7 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>4 15 15 9 -1.0</_>
        <_>9 18 5 3 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>14 3 6 9 -1.0</_>
        <_>16 6 2 3 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>2 4 8 5 -1.0</_>
        <_>6 4 4 5 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>15 5 2 12 -1.0</_>
        <_>15 9 2 4 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>7 7 10 9 -1.0</_>
        <_>7 10 10 3 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>15 16 8 6 -1.0</_>
        <_>19 16 4 6 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>4 10 9 9 -1.0</_>
        <_>7 13 3 3 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>7 6 2 9 -1.0</_>
        <_>7 9 2 3 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>7 2 12 3 -1.0</_>
        <_>7 3 12 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>13 15 11 8 -1.0</_>
        <_>13 19 11 4 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>12 9 1 3 -1.0</_>
        <_>12 10 1 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 22 7 2 -1.0</_>
        <_>0 23 7 1 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 9 3 11 -1.0</_>
        <_>1 9 1 11 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 11 4 6 -1.0</_>
        <_>11 13 4 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 8 4 1 -1.0</_>
        <_>12 8 2 1 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>23 1 1 6 -1.0</_>
        <_>23 4 1 3 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>13 15 6 6 -1.0</_>
        <_>13 15 3 3 2.0</_>
        <_>16 18 3 3 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>5 1 5 6 -1.0</_>
        <_>5 4 5 3 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 11 2 6 -1.0</_>
        <_>11 14 2 3 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 3 24 3 -1.0</_>
        <_>8 3 8 3 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>1 2 12 21 -1.0</_>
        <_>5 9 4 7 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 11 12 12 -1.0</_>
        <_>14 15 4 4 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>7 1 12 12 -1.0</_>
        <_>7 5 12 4 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>12 4 12 15 -1.0</_>
        <_>16 9 4 5 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 10 6 4 -1.0</_>
        <_>13 10 2 4 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>7 9 6 7 -1.0</_>
        <_>9 9 2 7 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 0 6 22 -1.0</_>
        <_>3 0 3 22 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 8 8 4 -1.0</_>
        <_>11 8 4 2 2.0</_>
        <_>15 10 4 2 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>13 15 4 3 -1.0</_>
        <_>15 15 2 3 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>5 18 14 6 -1.0</_>
        <_>5 21 14 3 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 6 6 7 -1.0</_>
        <_>14 6 3 7 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>6 8 2 6 -1.0</_>
        <_>6 10 2 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>7 7 6 3 -1.0</_>
        <_>10 7 3 3 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 10 6 11 -1.0</_>
        <_>11 10 2 11 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>21 5 3 14 -1.0</_>
        <_>22 5 1 14 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>5 15 12 2 -1.0</_>
        <_>9 15 4 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>6 16 4 1 -1.0</_>
        <_>8 16 2 1 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 12 3 3 -1.0</_>
        <_>11 13 3 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>3 15 10 4 -1.0</_>
        <_>3 15 5 2 2.0</_>
        <_>8 17 5 2 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>6 2 6 12 -1.0</_>
        <_>8 6 2 4 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>16 6 8 10 -1.0</_>
        <_>20 6 4 10 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>7 1 9 3 -1.0</_>
        <_>7 2 9 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>22 1 2 11 -1.0</_>
        <_>23 1 1 11 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 12 9 3 -1.0</_>
        <_>14 12 3 3 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>8 14 2 10 -1.0</_>
        <_>8 19 2 5 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>7 0 12 3 -1.0</_>
        <_>7 1 12 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>12 7 4 1 -1.0</_>
        <_>14 7 2 1 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>17 0 6 24 -1.0</_>
        <_>19 8 2 8 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>3 9 16 6 -1.0</_>
        <_>3 11 16 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 2 8 22 -1.0</_>
        <_>4 2 4 22 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>7 10 6 10 -1.0</_>
        <_>7 10 3 5 2.0</_>
        <_>10 15 3 5 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>7 14 9 3 -1.0</_>
        <_>10 15 3 1 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 10 9 4 -1.0</_>
        <_>14 10 3 4 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>2 0 16 6 -1.0</_>
        <_>2 3 16 3 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>2 8 7 9 -1.0</_>
        <_>2 11 7 3 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 16 24 8 -1.0</_>
        <_>0 20 24 4 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>16 6 8 7 -1.0</_>
        <_>20 6 4 7 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>8 4 4 10 -1.0</_>
        <_>8 4 2 5 2.0</_>
        <_>10 9 2 5 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 16 6 1 -1.0</_>
        <_>14 16 3 1 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>3 16 12 6 -1.0</_>
        <_>7 18 4 2 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 4 6 9 -1.0</_>
        <_>9 7 6 3 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>15 7 3 12 -1.0</_>
        <_>15 11 3 4 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>8 15 12 4 -1.0</_>
        <_>12 15 4 4 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 7 4 13 -1.0</_>
        <_>11 7 2 13 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>13 9 4 4 -1.0</_>
        <_>13 11 4 2 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 7 9 9 -1.0</_>
        <_>3 10 3 3 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 10 3 6 -1.0</_>
        <_>10 12 3 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>22 18 2 6 -1.0</_>
        <_>23 18 1 6 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>3 0 15 9 -1.0</_>
        <_>8 3 5 3 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>12 16 3 8 -1.0</_>
        <_>12 20 3 4 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>7 11 9 3 -1.0</_>
        <_>7 12 9 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>7 10 2 4 -1.0</_>
        <_>7 12 2 2 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>19 6 5 12 -1.0</_>
        <_>19 10 5 4 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 8 3 15 -1.0</_>
        <_>1 8 1 15 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 4 12 9 -1.0</_>
        <_>15 7 4 3 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>4 19 3 1 -1.0</_>
        <_>5 19 1 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>8 0 9 5 -1.0</_>
        <_>11 0 3 5 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>21 11 3 2 -1.0</_>
        <_>22 11 1 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>4 9 10 3 -1.0</_>
        <_>4 10 10 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>6 9 6 12 -1.0</_>
        <_>8 13 2 4 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 15 4 3 -1.0</_>
        <_>11 15 2 3 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>8 6 5 8 -1.0</_>
        <_>8 10 5 4 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>17 0 6 2 -1.0</_>
        <_>17 1 6 1 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>8 0 16 3 -1.0</_>
        <_>8 1 16 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>15 13 6 9 -1.0</_>
        <_>17 16 2 3 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>7 11 6 6 -1.0</_>
        <_>7 14 6 3 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>6 10 6 5 -1.0</_>
        <_>8 10 2 5 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 1 12 18 -1.0</_>
        <_>4 7 4 6 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>12 6 12 13 -1.0</_>
        <_>16 6 4 13 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>1 1 21 12 -1.0</_>
        <_>8 5 7 4 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>5 12 11 12 -1.0</_>
        <_>5 16 11 4 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>15 6 3 12 -1.0</_>
        <_>15 10 3 4 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 6 6 6 -1.0</_>
        <_>9 8 6 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 6 3 2 -1.0</_>
        <_>11 7 3 1 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>8 8 1 4 -1.0</_>
        <_>8 10 1 2 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>14 0 10 10 -1.0</_>
        <_>19 0 5 10 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>6 12 12 6 -1.0</_>
        <_>6 14 12 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>1 0 21 8 -1.0</_>
        <_>1 4 21 4 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 21 8 3 -1.0</_>
        <_>9 22 8 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 9 6 5 -1.0</_>
        <_>11 9 2 5 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>16 23 8 1 -1.0</_>
        <_>20 23 4 1 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>14 12 8 12 -1.0</_>
        <_>14 18 8 6 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>8 12 6 3 -1.0</_>
        <_>8 13 6 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>1 18 21 4 -1.0</_>
        <_>8 18 7 4 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>1 11 9 4 -1.0</_>
        <_>4 11 3 4 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 11 3 3 -1.0</_>
        <_>10 11 1 3 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>7 8 10 1 -1.0</_>
        <_>12 8 5 1 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>8 14 12 3 -1.0</_>
        <_>12 15 4 1 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>13 1 1 6 -1.0</_>
        <_>13 3 1 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>3 8 9 6 -1.0</_>
        <_>6 10 3 2 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 0 3 2 -1.0</_>
        <_>0 1 3 1 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 6 3 6 -1.0</_>
        <_>11 8 1 2 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 5 3 16 -1.0</_>
        <_>1 5 1 16 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>1 0 2 10 -1.0</_>
        <_>1 5 2 5 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>8 13 2 4 -1.0</_>
        <_>8 15 2 2 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>17 4 6 15 -1.0</_>
        <_>17 9 6 5 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 19 9 5 -1.0</_>
        <_>13 19 3 5 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 17 7 4 -1.0</_>
        <_>0 19 7 2 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 5 6 8 -1.0</_>
        <_>11 5 3 4 2.0</_>
        <_>14 9 3 4 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>8 10 1 4 -1.0</_>
        <_>8 12 1 2 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>6 0 3 18 -1.0</_>
        <_>7 6 1 6 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>12 9 8 6 -1.0</_>
        <_>12 11 8 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 11 2 8 -1.0</_>
        <_>11 11 1 4 2.0</_>
        <_>12 15 1 4 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>17 14 1 9 -1.0</_>
        <_>17 17 1 3 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 10 6 3 -1.0</_>
        <_>11 10 2 3 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 3 8 20 -1.0</_>
        <_>4 3 4 20 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 8 6 1 -1.0</_>
        <_>12 8 3 1 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>12 12 1 6 -1.0</_>
        <_>12 14 1 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>2 18 20 6 -1.0</_>
        <_>2 21 20 3 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>16 0 1 8 -1.0</_>
        <_>16 4 1 4 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 6 4 8 -1.0</_>
        <_>11 10 4 4 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>15 10 1 4 -1.0</_>
        <_>15 12 1 2 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>17 9 6 7 -1.0</_>
        <_>19 9 2 7 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>5 15 12 7 -1.0</_>
        <_>9 15 4 7 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>7 8 6 10 -1.0</_>
        <_>10 8 3 10 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>8 15 15 4 -1.0</_>
        <_>13 15 5 4 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 7 6 12 -1.0</_>
        <_>2 11 2 4 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>6 11 6 6 -1.0</_>
        <_>8 13 2 2 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>1 0 21 3 -1.0</_>
        <_>1 1 21 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>12 7 1 6 -1.0</_>
        <_>12 9 1 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 0 24 6 -1.0</_>
        <_>8 2 8 2 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 3 6 9 -1.0</_>
        <_>11 6 2 3 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 14 9 3 -1.0</_>
        <_>12 15 3 1 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>6 21 6 3 -1.0</_>
        <_>6 22 6 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>12 10 4 14 -1.0</_>
        <_>12 10 2 7 2.0</_>
        <_>14 17 2 7 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 7 9 6 -1.0</_>
        <_>3 7 3 6 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>8 1 1 18 -1.0</_>
        <_>8 7 1 6 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>16 7 8 5 -1.0</_>
        <_>20 7 4 5 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>7 12 7 3 -1.0</_>
        <_>7 13 7 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>16 13 1 4 -1.0</_>
        <_>16 15 1 2 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>18 15 5 4 -1.0</_>
        <_>18 17 5 2 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>1 14 15 3 -1.0</_>
        <_>6 15 5 1 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>8 12 12 4 -1.0</_>
        <_>8 12 6 2 2.0</_>
        <_>14 14 6 2 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 6 9 3 -1.0</_>
        <_>13 6 3 3 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 0 2 16 -1.0</_>
        <_>0 8 2 8 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 10 3 2 -1.0</_>
        <_>10 10 1 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 8 3 13 -1.0</_>
        <_>1 8 1 13 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>7 2 12 9 -1.0</_>
        <_>11 5 4 3 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>21 15 3 8 -1.0</_>
        <_>22 15 1 8 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>22 20 1 4 -1.0</_>
        <_>22 22 1 2 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>7 11 3 4 -1.0</_>
        <_>7 13 3 2 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>8 7 2 2 -1.0</_>
        <_>8 8 2 1 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>12 8 9 12 -1.0</_>
        <_>15 12 3 4 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>16 1 3 3 -1.0</_>
        <_>17 2 1 1 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 15 1 8 -1.0</_>
        <_>9 19 1 4 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 8 3 3 -1.0</_>
        <_>10 9 3 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 7 3 6 -1.0</_>
        <_>10 10 3 3 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 11 24 12 -1.0</_>
        <_>8 15 8 4 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>12 1 12 15 -1.0</_>
        <_>16 6 4 5 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>15 6 1 15 -1.0</_>
        <_>15 11 1 5 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>6 3 6 11 -1.0</_>
        <_>8 3 2 11 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>4 0 4 24 -1.0</_>
        <_>4 8 4 8 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>8 8 9 1 -1.0</_>
        <_>11 8 3 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>6 10 12 5 -1.0</_>
        <_>10 10 4 5 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>6 15 9 2 -1.0</_>
        <_>9 15 3 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>15 17 8 7 -1.0</_>
        <_>19 17 4 7 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>6 0 9 9 -1.0</_>
        <_>6 3 9 3 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>7 11 6 6 -1.0</_>
        <_>9 13 2 2 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 6 10 4 -1.0</_>
        <_>5 6 5 4 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>12 7 6 4 -1.0</_>
        <_>14 7 2 4 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>4 21 16 3 -1.0</_>
        <_>4 22 16 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>17 1 4 14 -1.0</_>
        <_>17 8 4 7 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>5 11 8 6 -1.0</_>
        <_>5 11 4 3 2.0</_>
        <_>9 14 4 3 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>15 10 2 6 -1.0</_>
        <_>15 13 2 3 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>1 17 12 3 -1.0</_>
        <_>5 18 4 1 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 13 11 3 -1.0</_>
        <_>10 14 11 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>21 10 3 1 -1.0</_>
        <_>22 10 1 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 0 2 8 -1.0</_>
        <_>0 4 2 4 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 5 12 12 -1.0</_>
        <_>15 9 4 4 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 16 1 8 -1.0</_>
        <_>9 20 1 4 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 9 3 3 -1.0</_>
        <_>10 9 1 3 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>16 13 8 3 -1.0</_>
        <_>20 13 4 3 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 0 8 3 -1.0</_>
        <_>10 1 8 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>8 14 4 6 -1.0</_>
        <_>8 14 2 3 2.0</_>
        <_>10 17 2 3 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>12 8 3 7 -1.0</_>
        <_>13 8 1 7 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>20 22 4 2 -1.0</_>
        <_>22 22 2 2 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>21 7 3 12 -1.0</_>
        <_>21 11 3 4 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 6 6 6 -1.0</_>
        <_>11 8 2 2 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 20 4 4 -1.0</_>
        <_>0 22 4 2 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 13 3 3 -1.0</_>
        <_>1 13 1 3 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>8 11 6 1 -1.0</_>
        <_>10 11 2 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 9 2 5 -1.0</_>
        <_>12 9 1 5 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>13 5 10 2 -1.0</_>
        <_>18 5 5 2 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>22 2 2 5 -1.0</_>
        <_>23 2 1 5 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 11 6 3 -1.0</_>
        <_>11 11 2 3 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>8 4 14 16 -1.0</_>
        <_>8 12 14 8 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>6 5 9 3 -1.0</_>
        <_>9 5 3 3 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>11 0 12 12 -1.0</_>
        <_>15 4 4 4 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>8 12 6 9 -1.0</_>
        <_>10 15 2 3 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>7 10 11 6 -1.0</_>
        <_>7 12 11 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>8 8 11 6 -1.0</_>
        <_>8 10 11 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>9 17 9 5 -1.0</_>
        <_>12 17 3 5 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 5 2 19 -1.0</_>
        <_>1 5 1 19 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>4 9 11 6 -1.0</_>
        <_>4 11 11 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>4 4 6 12 -1.0</_>
        <_>6 8 2 4 9.0</_>
      </rects></_>
    <_>
      <rects>
        <_>0 6 2 2 -1.0</_>
        <_>0 6 1 1 2.0</_>
        <_>1 7 1 1 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>21 13 3 4 -1.0</_>
        <_>22 13 1 4 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>4 2 14 20 -1.0</_>
        <_>4 2 7 10 2.0</_>
        <_>11 12 7 10 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>2 2 18 22 -1.0</_>
        <_>8 2 6 22 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>2 9 3 3 -1.0</_>
        <_>3 9 1 3 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>10 11 5 6 -1.0</_>
        <_>10 13 5 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>13 14 4 3 -1.0</_>
        <_>15 14 2 3 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>16 9 5 6 -1.0</_>
        <_>16 11 5 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>1 13 2 4 -1.0</_>
        <_>1 13 1 2 2.0</_>
        <_>2 15 1 2 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>5 0 4 10 -1.0</_>
        <_>5 5 4 5 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>3 19 3 1 -1.0</_>
        <_>4 19 1 1 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>14 6 3 6 -1.0</_>
        <_>14 8 3 2 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>16 15 4 6 -1.0</_>
        <_>16 15 2 3 2.0</_>
        <_>18 18 2 3 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>13 16 2 8 -1.0</_>
        <_>13 20 2 4 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>13 7 3 10 -1.0</_>
        <_>14 7 1 10 3.0</_>
      </rects></_>
    <_>
      <rects>
        <_>22 6 2 14 -1.0</_>
        <_>23 6 1 14 2.0</_>
      </rects></_>
    <_>
      <rects>
        <_>2 13 5 3 -1.0</_>
        <_>2 14 5 1 3.0</_>
      </rects></_>
  </features>
</cascade>
</opencv_storage>
