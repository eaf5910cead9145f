<additional plan_id="4d7d0c719196d661">
  <tlLogic id="A0" type="static" programID="incumbent@00:00" offset="0">
    <phase duration="38" state="srrrgGGrsrrrgGGr" name="ETWT" />
    <phase duration="3" state="srrryyyrsrrryyyr" name="ETWT:y" />
    <phase duration="2" state="srrrsrrrsrrrsrrr" name="ETWT:r" />
    <phase duration="12" state="srrrsrrGsrrrsrrG" name="ELWL" />
    <phase duration="3" state="srrrsrrysrrrsrry" name="ELWL:y" />
    <phase duration="2" state="srrrsrrrsrrrsrrr" name="ELWL:r" />
    <phase duration="26" state="gGGrsrrrgGGrsrrr" name="NTST" />
    <phase duration="3" state="yyyrsrrryyyrsrrr" name="NTST:y" />
    <phase duration="2" state="srrrsrrrsrrrsrrr" name="NTST:r" />
    <phase duration="10" state="srrGsrrrsrrGsrrr" name="NLSL" />
    <phase duration="3" state="srrysrrrsrrysrrr" name="NLSL:y" />
    <phase duration="2" state="srrrsrrrsrrrsrrr" name="NLSL:r" />
    <phase duration="22" state="rrrrrrrrrrrrrrrr" name="PED" />
    <phase duration="2" state="srrrsrrrsrrrsrrr" name="PED:r" />
    <param key="period" value="00:00-24:00" />
  </tlLogic>
  <tlLogic id="A1" type="static" programID="incumbent@00:00" offset="0">
    <phase duration="38" state="srrrgGGrsrrrgGGr" name="ETWT" />
    <phase duration="3" state="srrryyyrsrrryyyr" name="ETWT:y" />
    <phase duration="2" state="srrrsrrrsrrrsrrr" name="ETWT:r" />
    <phase duration="12" state="srrrsrrGsrrrsrrG" name="ELWL" />
    <phase duration="3" state="srrrsrrysrrrsrry" name="ELWL:y" />
    <phase duration="2" state="srrrsrrrsrrrsrrr" name="ELWL:r" />
    <phase duration="26" state="gGGrsrrrgGGrsrrr" name="NTST" />
    <phase duration="3" state="yyyrsrrryyyrsrrr" name="NTST:y" />
    <phase duration="2" state="srrrsrrrsrrrsrrr" name="NTST:r" />
    <phase duration="10" state="srrGsrrrsrrGsrrr" name="NLSL" />
    <phase duration="3" state="srrysrrrsrrysrrr" name="NLSL:y" />
    <phase duration="2" state="srrrsrrrsrrrsrrr" name="NLSL:r" />
    <phase duration="22" state="rrrrrrrrrrrrrrrr" name="PED" />
    <phase duration="2" state="srrrsrrrsrrrsrrr" name="PED:r" />
    <param key="period" value="00:00-24:00" />
  </tlLogic>
  <tlLogic id="B0" type="static" programID="incumbent@00:00" offset="0">
    <phase duration="38" state="srrrgGGrsrrrgGGr" name="ETWT" />
    <phase duration="3" state="srrryyyrsrrryyyr" name="ETWT:y" />
    <phase duration="2" state="srrrsrrrsrrrsrrr" name="ETWT:r" />
    <phase duration="12" state="srrrsrrGsrrrsrrG" name="ELWL" />
    <phase duration="3" state="srrrsrrysrrrsrry" name="ELWL:y" />
    <phase duration="2" state="srrrsrrrsrrrsrrr" name="ELWL:r" />
    <phase duration="26" state="gGGrsrrrgGGrsrrr" name="NTST" />
    <phase duration="3" state="yyyrsrrryyyrsrrr" name="NTST:y" />
    <phase duration="2" state="srrrsrrrsrrrsrrr" name="NTST:r" />
    <phase duration="10" state="srrGsrrrsrrGsrrr" name="NLSL" />
    <phase duration="3" state="srrysrrrsrrysrrr" name="NLSL:y" />
    <phase duration="2" state="srrrsrrrsrrrsrrr" name="NLSL:r" />
    <phase duration="22" state="rrrrrrrrrrrrrrrr" name="PED" />
    <phase duration="2" state="srrrsrrrsrrrsrrr" name="PED:r" />
    <param key="period" value="00:00-24:00" />
  </tlLogic>
  <tlLogic id="B1" type="static" programID="incumbent@00:00" offset="0">
    <phase duration="38" state="srrrgGGrsrrrgGGr" name="ETWT" />
    <phase duration="3" state="srrryyyrsrrryyyr" name="ETWT:y" />
    <phase duration="2" state="srrrsrrrsrrrsrrr" name="ETWT:r" />
    <phase duration="12" state="srrrsrrGsrrrsrrG" name="ELWL" />
    <phase duration="3" state="srrrsrrysrrrsrry" name="ELWL:y" />
    <phase duration="2" state="srrrsrrrsrrrsrrr" name="ELWL:r" />
    <phase duration="26" state="gGGrsrrrgGGrsrrr" name="NTST" />
    <phase duration="3" state="yyyrsrrryyyrsrrr" name="NTST:y" />
    <phase duration="2" state="srrrsrrrsrrrsrrr" name="NTST:r" />
    <phase duration="10" state="srrGsrrrsrrGsrrr" name="NLSL" />
    <phase duration="3" state="srrysrrrsrrysrrr" name="NLSL:y" />
    <phase duration="2" state="srrrsrrrsrrrsrrr" name="NLSL:r" />
    <phase duration="22" state="rrrrrrrrrrrrrrrr" name="PED" />
    <phase duration="2" state="srrrsrrrsrrrsrrr" name="PED:r" />
    <param key="period" value="00:00-24:00" />
  </tlLogic>
  <tlLogic id="C0" type="static" programID="incumbent@00:00" offset="0">
    <phase duration="38" state="srrrgGGrsrrrgGGr" name="ETWT" />
    <phase duration="3" state="srrryyyrsrrryyyr" name="ETWT:y" />
    <phase duration="2" state="srrrsrrrsrrrsrrr" name="ETWT:r" />
    <phase duration="12" state="srrrsrrGsrrrsrrG" name="ELWL" />
    <phase duration="3" state="srrrsrrysrrrsrry" name="ELWL:y" />
    <phase duration="2" state="srrrsrrrsrrrsrrr" name="ELWL:r" />
    <phase duration="26" state="gGGrsrrrgGGrsrrr" name="NTST" />
    <phase duration="3" state="yyyrsrrryyyrsrrr" name="NTST:y" />
    <phase duration="2" state="srrrsrrrsrrrsrrr" name="NTST:r" />
    <phase duration="10" state="srrGsrrrsrrGsrrr" name="NLSL" />
    <phase duration="3" state="srrysrrrsrrysrrr" name="NLSL:y" />
    <phase duration="2" state="srrrsrrrsrrrsrrr" name="NLSL:r" />
    <phase duration="22" state="rrrrrrrrrrrrrrrr" name="PED" />
    <phase duration="2" state="srrrsrrrsrrrsrrr" name="PED:r" />
    <param key="period" value="00:00-24:00" />
  </tlLogic>
  <tlLogic id="C1" type="static" programID="incumbent@00:00" offset="0">
    <phase duration="38" state="srrrgGGrsrrrgGGr" name="ETWT" />
    <phase duration="3" state="srrryyyrsrrryyyr" name="ETWT:y" />
    <phase duration="2" state="srrrsrrrsrrrsrrr" name="ETWT:r" />
    <phase duration="12" state="srrrsrrGsrrrsrrG" name="ELWL" />
    <phase duration="3" state="srrrsrrysrrrsrry" name="ELWL:y" />
    <phase duration="2" state="srrrsrrrsrrrsrrr" name="ELWL:r" />
    <phase duration="26" state="gGGrsrrrgGGrsrrr" name="NTST" />
    <phase duration="3" state="yyyrsrrryyyrsrrr" name="NTST:y" />
    <phase duration="2" state="srrrsrrrsrrrsrrr" name="NTST:r" />
    <phase duration="10" state="srrGsrrrsrrGsrrr" name="NLSL" />
    <phase duration="3" state="srrysrrrsrrysrrr" name="NLSL:y" />
    <phase duration="2" state="srrrsrrrsrrrsrrr" name="NLSL:r" />
    <phase duration="22" state="rrrrrrrrrrrrrrrr" name="PED" />
    <phase duration="2" state="srrrsrrrsrrrsrrr" name="PED:r" />
    <param key="period" value="00:00-24:00" />
  </tlLogic>
  <tlLogic id="D0" type="static" programID="incumbent@00:00" offset="0">
    <phase duration="38" state="srrrgGGrsrrrgGGr" name="ETWT" />
    <phase duration="3" state="srrryyyrsrrryyyr" name="ETWT:y" />
    <phase duration="2" state="srrrsrrrsrrrsrrr" name="ETWT:r" />
    <phase duration="12" state="srrrsrrGsrrrsrrG" name="ELWL" />
    <phase duration="3" state="srrrsrrysrrrsrry" name="ELWL:y" />
    <phase duration="2" state="srrrsrrrsrrrsrrr" name="ELWL:r" />
    <phase duration="26" state="gGGrsrrrgGGrsrrr" name="NTST" />
    <phase duration="3" state="yyyrsrrryyyrsrrr" name="NTST:y" />
    <phase duration="2" state="srrrsrrrsrrrsrrr" name="NTST:r" />
    <phase duration="10" state="srrGsrrrsrrGsrrr" name="NLSL" />
    <phase duration="3" state="srrysrrrsrrysrrr" name="NLSL:y" />
    <phase duration="2" state="srrrsrrrsrrrsrrr" name="NLSL:r" />
    <phase duration="22" state="rrrrrrrrrrrrrrrr" name="PED" />
    <phase duration="2" state="srrrsrrrsrrrsrrr" name="PED:r" />
    <param key="period" value="00:00-24:00" />
  </tlLogic>
  <tlLogic id="D1" type="static" programID="incumbent@00:00" offset="0">
    <phase duration="38" state="srrrgGGrsrrrgGGr" name="ETWT" />
    <phase duration="3" state="srrryyyrsrrryyyr" name="ETWT:y" />
    <phase duration="2" state="srrrsrrrsrrrsrrr" name="ETWT:r" />
    <phase duration="12" state="srrrsrrGsrrrsrrG" name="ELWL" />
    <phase duration="3" state="srrrsrrysrrrsrry" name="ELWL:y" />
    <phase duration="2" state="srrrsrrrsrrrsrrr" name="ELWL:r" />
    <phase duration="26" state="gGGrsrrrgGGrsrrr" name="NTST" />
    <phase duration="3" state="yyyrsrrryyyrsrrr" name="NTST:y" />
    <phase duration="2" state="srrrsrrrsrrrsrrr" name="NTST:r" />
    <phase duration="10" state="srrGsrrrsrrGsrrr" name="NLSL" />
    <phase duration="3" state="srrysrrrsrrysrrr" name="NLSL:y" />
    <phase duration="2" state="srrrsrrrsrrrsrrr" name="NLSL:r" />
    <phase duration="22" state="rrrrrrrrrrrrrrrr" name="PED" />
    <phase duration="2" state="srrrsrrrsrrrsrrr" name="PED:r" />
    <param key="period" value="00:00-24:00" />
  </tlLogic>
  <tlLogic id="E0" type="static" programID="incumbent@00:00" offset="0">
    <phase duration="38" state="srrrgGGrsrrrgGGr" name="ETWT" />
    <phase duration="3" state="srrryyyrsrrryyyr" name="ETWT:y" />
    <phase duration="2" state="srrrsrrrsrrrsrrr" name="ETWT:r" />
    <phase duration="12" state="srrrsrrGsrrrsrrG" name="ELWL" />
    <phase duration="3" state="srrrsrrysrrrsrry" name="ELWL:y" />
    <phase duration="2" state="srrrsrrrsrrrsrrr" name="ELWL:r" />
    <phase duration="26" state="gGGrsrrrgGGrsrrr" name="NTST" />
    <phase duration="3" state="yyyrsrrryyyrsrrr" name="NTST:y" />
    <phase duration="2" state="srrrsrrrsrrrsrrr" name="NTST:r" />
    <phase duration="10" state="srrGsrrrsrrGsrrr" name="NLSL" />
    <phase duration="3" state="srrysrrrsrrysrrr" name="NLSL:y" />
    <phase duration="2" state="srrrsrrrsrrrsrrr" name="NLSL:r" />
    <phase duration="22" state="rrrrrrrrrrrrrrrr" name="PED" />
    <phase duration="2" state="srrrsrrrsrrrsrrr" name="PED:r" />
    <param key="period" value="00:00-24:00" />
  </tlLogic>
  <tlLogic id="E1" type="static" programID="incumbent@00:00" offset="0">
    <phase duration="38" state="srrrgGGrsrrrgGGr" name="ETWT" />
    <phase duration="3" state="srrryyyrsrrryyyr" name="ETWT:y" />
    <phase duration="2" state="srrrsrrrsrrrsrrr" name="ETWT:r" />
    <phase duration="12" state="srrrsrrGsrrrsrrG" name="ELWL" />
    <phase duration="3" state="srrrsrrysrrrsrry" name="ELWL:y" />
    <phase duration="2" state="srrrsrrrsrrrsrrr" name="ELWL:r" />
    <phase duration="26" state="gGGrsrrrgGGrsrrr" name="NTST" />
    <phase duration="3" state="yyyrsrrryyyrsrrr" name="NTST:y" />
    <phase duration="2" state="srrrsrrrsrrrsrrr" name="NTST:r" />
    <phase duration="10" state="srrGsrrrsrrGsrrr" name="NLSL" />
    <phase duration="3" state="srrysrrrsrrysrrr" name="NLSL:y" />
    <phase duration="2" state="srrrsrrrsrrrsrrr" name="NLSL:r" />
    <phase duration="22" state="rrrrrrrrrrrrrrrr" name="PED" />
    <phase duration="2" state="srrrsrrrsrrrsrrr" name="PED:r" />
    <param key="period" value="00:00-24:00" />
  </tlLogic>
</additional>
