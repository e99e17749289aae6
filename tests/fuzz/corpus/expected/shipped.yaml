# Expected directions of the parameter -> output relations of the seed's two uncertainty
# and sensitivity studies, for test V-8 (model plausibility). Written and committed BEFORE
# any UQ run: nothing here was read from a model output, and nothing may be changed after
# a run to agree with it (change a direction only for a new source, and say so in git).
ventcred: expected-directions
author: ventcred developers
date: 2026-12-17
description: >-
  The seed's V-8 compares the signs of the input-output correlations of its sensitivity
  analysis with expert opinion ("The predicted increases and decreases agree with expert
  judgment.") but publishes neither the expected signs nor their sources. This file
  states them as data. Rule: the seed's own narrative (section "Uncertainty Assessment")
  where it states a direction, quoted; otherwise a physiology text, cited; otherwise the
  reasoned opinion of the ventcred developers, marked "expert opinion"; and "not stated"
  where none of these gives a sign. Where a physiology text disagrees with the seed's
  stated sign, the seed's sign is the expectation and the disagreement is recorded under
  conflict, for the reviewer and the V-8 report. A direction is confirmed only when the
  model's interval of the sensitivity measure excludes zero (issue 10); "none" expects an
  interval that includes zero; "not stated" pairs are reported, never judged.
signs:
  - {sign: "+", meaning: "the output rises when the parameter rises"}
  - {sign: "-", meaning: "the output falls when the parameter rises"}
  - {sign: none, meaning: "no material effect expected"}
  - {sign: not stated, meaning: "no source gives a sign; reported, not judged"}
parameters: "as named in validation/uq/lung-gas.yaml and validation/uq/centre.yaml (branch uq), e.g. R sets both r_insp and r_exp"
studies:
  - study: lung-gas
    file: validation/uq/lung-gas.yaml
    setting: "passive healthy adult, pressure control 15/5 cmH2O, 15 /min, Ti 1 s; outputs over the last 5 min of 60 min"
    pairs:
      - parameter: "R"
        output: VT
        expected: "-"
        basis: "seed"
        seed_quote: "VT~was chiefly negatively associated with lung and chest-wall elastance $E_L$, $E_{\\mathrm{CW}}$, while airway resistance $R$ became limiting when the time constant $\\tau = R \\cdot C$ approached $T_{\\mathrm{insp}}$."
        reason: "the seed states R limits VT when tau = R*C approaches Ti; physiology agrees (pressure control of a passive lung)"
        sources:
          - "seed, Uncertainty Assessment"
          - "Marini JJ, Crooke PS 3rd. A general mathematical model for respiratory dynamics relevant to the clinical setting. Am Rev Respir Dis. 1993;147(1):14-24 (pressure control of a passive single-compartment lung: VT = C dP (1 - exp(-Ti/tau)); not checked against the paper)"
        note: "conditional in the seed: with the nominal healthy tau well below the study's Ti of 1 s the effect is expected to be small, but its sign is negative"
      - parameter: "E_L"
        output: VT
        expected: "-"
        basis: "seed"
        seed_quote: "VT~was chiefly negatively associated with lung and chest-wall elastance $E_L$, $E_{\\mathrm{CW}}$, while airway resistance $R$ became limiting when the time constant $\\tau = R \\cdot C$ approached $T_{\\mathrm{insp}}$."
        reason: "stated by the seed"
        sources:
          - "seed, Uncertainty Assessment"
          - "Marini JJ, Crooke PS 3rd. A general mathematical model for respiratory dynamics relevant to the clinical setting. Am Rev Respir Dis. 1993;147(1):14-24 (pressure control of a passive single-compartment lung: VT = C dP (1 - exp(-Ti/tau)); not checked against the paper)"
      - parameter: "E_CW"
        output: VT
        expected: "-"
        basis: "seed"
        seed_quote: "VT~was chiefly negatively associated with lung and chest-wall elastance $E_L$, $E_{\\mathrm{CW}}$, while airway resistance $R$ became limiting when the time constant $\\tau = R \\cdot C$ approached $T_{\\mathrm{insp}}$."
        reason: "stated by the seed"
        sources:
          - "seed, Uncertainty Assessment"
          - "Marini JJ, Crooke PS 3rd. A general mathematical model for respiratory dynamics relevant to the clinical setting. Am Rev Respir Dis. 1993;147(1):14-24 (pressure control of a passive single-compartment lung: VT = C dP (1 - exp(-Ti/tau)); not checked against the paper)"
      - parameter: "f_VD"
        output: VT
        expected: "none"
        basis: "expert opinion"
        seed_quote: "UQ/SA for the lung mechanics submodel showed very low uncertainty for \\vt."
        reason: "expert opinion: the study's patient is passive (no effort, no respiratory centre) on pressure control at a set rate, so VT is fixed by the set pressure, the rate, Ti and the respiratory mechanics; a gas-exchange or blood parameter has no physiological path to VT in this setting. Consistent with the seed's statement of a very low VT uncertainty."
        sources:
          - "seed, Uncertainty Assessment (scenario and low VT uncertainty)"
      - parameter: "V_D"
        output: VT
        expected: "none"
        basis: "expert opinion"
        seed_quote: "UQ/SA for the lung mechanics submodel showed very low uncertainty for \\vt."
        reason: "expert opinion: the study's patient is passive (no effort, no respiratory centre) on pressure control at a set rate, so VT is fixed by the set pressure, the rate, Ti and the respiratory mechanics; a gas-exchange or blood parameter has no physiological path to VT in this setting. Consistent with the seed's statement of a very low VT uncertainty."
        sources:
          - "seed, Uncertainty Assessment (scenario and low VT uncertainty)"
      - parameter: "f_s"
        output: VT
        expected: "none"
        basis: "expert opinion"
        seed_quote: "UQ/SA for the lung mechanics submodel showed very low uncertainty for \\vt."
        reason: "expert opinion: the study's patient is passive (no effort, no respiratory centre) on pressure control at a set rate, so VT is fixed by the set pressure, the rate, Ti and the respiratory mechanics; a gas-exchange or blood parameter has no physiological path to VT in this setting. Consistent with the seed's statement of a very low VT uncertainty."
        sources:
          - "seed, Uncertainty Assessment (scenario and low VT uncertainty)"
      - parameter: "Q"
        output: VT
        expected: "none"
        basis: "expert opinion"
        seed_quote: "UQ/SA for the lung mechanics submodel showed very low uncertainty for \\vt."
        reason: "expert opinion: the study's patient is passive (no effort, no respiratory centre) on pressure control at a set rate, so VT is fixed by the set pressure, the rate, Ti and the respiratory mechanics; a gas-exchange or blood parameter has no physiological path to VT in this setting. Consistent with the seed's statement of a very low VT uncertainty."
        sources:
          - "seed, Uncertainty Assessment (scenario and low VT uncertainty)"
      - parameter: "D_L,O2"
        output: VT
        expected: "none"
        basis: "expert opinion"
        seed_quote: "UQ/SA for the lung mechanics submodel showed very low uncertainty for \\vt."
        reason: "expert opinion: the study's patient is passive (no effort, no respiratory centre) on pressure control at a set rate, so VT is fixed by the set pressure, the rate, Ti and the respiratory mechanics; a gas-exchange or blood parameter has no physiological path to VT in this setting. Consistent with the seed's statement of a very low VT uncertainty."
        sources:
          - "seed, Uncertainty Assessment (scenario and low VT uncertainty)"
      - parameter: "D_L,CO2"
        output: VT
        expected: "none"
        basis: "expert opinion"
        seed_quote: "UQ/SA for the lung mechanics submodel showed very low uncertainty for \\vt."
        reason: "expert opinion: the study's patient is passive (no effort, no respiratory centre) on pressure control at a set rate, so VT is fixed by the set pressure, the rate, Ti and the respiratory mechanics; a gas-exchange or blood parameter has no physiological path to VT in this setting. Consistent with the seed's statement of a very low VT uncertainty."
        sources:
          - "seed, Uncertainty Assessment (scenario and low VT uncertainty)"
      - parameter: "V_c"
        output: VT
        expected: "none"
        basis: "expert opinion"
        seed_quote: "UQ/SA for the lung mechanics submodel showed very low uncertainty for \\vt."
        reason: "expert opinion: the study's patient is passive (no effort, no respiratory centre) on pressure control at a set rate, so VT is fixed by the set pressure, the rate, Ti and the respiratory mechanics; a gas-exchange or blood parameter has no physiological path to VT in this setting. Consistent with the seed's statement of a very low VT uncertainty."
        sources:
          - "seed, Uncertainty Assessment (scenario and low VT uncertainty)"
      - parameter: "MP_t,O2"
        output: VT
        expected: "none"
        basis: "expert opinion"
        seed_quote: "UQ/SA for the lung mechanics submodel showed very low uncertainty for \\vt."
        reason: "expert opinion: the study's patient is passive (no effort, no respiratory centre) on pressure control at a set rate, so VT is fixed by the set pressure, the rate, Ti and the respiratory mechanics; a gas-exchange or blood parameter has no physiological path to VT in this setting. Consistent with the seed's statement of a very low VT uncertainty."
        sources:
          - "seed, Uncertainty Assessment (scenario and low VT uncertainty)"
      - parameter: "MP_t,CO2"
        output: VT
        expected: "none"
        basis: "expert opinion"
        seed_quote: "UQ/SA for the lung mechanics submodel showed very low uncertainty for \\vt."
        reason: "expert opinion: the study's patient is passive (no effort, no respiratory centre) on pressure control at a set rate, so VT is fixed by the set pressure, the rate, Ti and the respiratory mechanics; a gas-exchange or blood parameter has no physiological path to VT in this setting. Consistent with the seed's statement of a very low VT uncertainty."
        sources:
          - "seed, Uncertainty Assessment (scenario and low VT uncertainty)"
      - parameter: "V_B"
        output: VT
        expected: "none"
        basis: "expert opinion"
        seed_quote: "UQ/SA for the lung mechanics submodel showed very low uncertainty for \\vt."
        reason: "expert opinion: the study's patient is passive (no effort, no respiratory centre) on pressure control at a set rate, so VT is fixed by the set pressure, the rate, Ti and the respiratory mechanics; a gas-exchange or blood parameter has no physiological path to VT in this setting. Consistent with the seed's statement of a very low VT uncertainty."
        sources:
          - "seed, Uncertainty Assessment (scenario and low VT uncertainty)"
      - parameter: "T_h"
        output: VT
        expected: "none"
        basis: "expert opinion"
        seed_quote: "UQ/SA for the lung mechanics submodel showed very low uncertainty for \\vt."
        reason: "expert opinion: the study's patient is passive (no effort, no respiratory centre) on pressure control at a set rate, so VT is fixed by the set pressure, the rate, Ti and the respiratory mechanics; a gas-exchange or blood parameter has no physiological path to VT in this setting. Consistent with the seed's statement of a very low VT uncertainty."
        sources:
          - "seed, Uncertainty Assessment (scenario and low VT uncertainty)"
      - parameter: "sigma_O2"
        output: VT
        expected: "none"
        basis: "expert opinion"
        seed_quote: "UQ/SA for the lung mechanics submodel showed very low uncertainty for \\vt."
        reason: "expert opinion: the study's patient is passive (no effort, no respiratory centre) on pressure control at a set rate, so VT is fixed by the set pressure, the rate, Ti and the respiratory mechanics; a gas-exchange or blood parameter has no physiological path to VT in this setting. Consistent with the seed's statement of a very low VT uncertainty."
        sources:
          - "seed, Uncertainty Assessment (scenario and low VT uncertainty)"
      - parameter: "sigma_CO2"
        output: VT
        expected: "none"
        basis: "expert opinion"
        seed_quote: "UQ/SA for the lung mechanics submodel showed very low uncertainty for \\vt."
        reason: "expert opinion: the study's patient is passive (no effort, no respiratory centre) on pressure control at a set rate, so VT is fixed by the set pressure, the rate, Ti and the respiratory mechanics; a gas-exchange or blood parameter has no physiological path to VT in this setting. Consistent with the seed's statement of a very low VT uncertainty."
        sources:
          - "seed, Uncertainty Assessment (scenario and low VT uncertainty)"
      - parameter: "delta"
        output: VT
        expected: "not stated"
        basis: "none"
        reason: "no source states a direction; delta enters no equation of ventcred (bicarbonate kinetics at equilibrium, errata E32), so no direction can be observed"
        sources: []
        note: "unused in the model (validation/uq/lung-gas.yaml lists it under unused)"
      - parameter: "FRC"
        output: VT
        expected: "not stated"
        basis: "none"
        reason: "the seed states no direction; in real lungs compliance depends on where FRC lies on the pressure-volume curve, and the study varies FRC at fixed elastances, so no text read gives a sign for this setting"
        sources: []
      - parameter: "R"
        output: etCO2
        expected: "+"
        basis: "expert opinion"
        seed_quote: "VT~was chiefly negatively associated with lung and chest-wall elastance $E_L$, $E_{\\mathrm{CW}}$, while airway resistance $R$ became limiting when the time constant $\\tau = R \\cdot C$ approached $T_{\\mathrm{insp}}$."
        reason: "the seed gives the sign on VT only (negative); at a fixed rate a smaller VT lowers alveolar ventilation, which raises alveolar and end-tidal PCO2 by the alveolar ventilation equation"
        sources:
          - "seed, Uncertainty Assessment"
          - "Lumb AB. Nunn's Applied Respiratory Physiology. 8th ed. Elsevier; 2017: the alveolar ventilation equation PACO2 = 0.863 VCO2 / VA, VA = RR (VT - VD) (as quoted in ../shared/reference/README.md, V-1 [S]; the chapter was not read)"
      - parameter: "E_L"
        output: etCO2
        expected: "+"
        basis: "expert opinion"
        seed_quote: "VT~was chiefly negatively associated with lung and chest-wall elastance $E_L$, $E_{\\mathrm{CW}}$, while airway resistance $R$ became limiting when the time constant $\\tau = R \\cdot C$ approached $T_{\\mathrm{insp}}$."
        reason: "the seed gives the sign on VT only (negative); at a fixed rate a smaller VT lowers alveolar ventilation, which raises alveolar and end-tidal PCO2 by the alveolar ventilation equation"
        sources:
          - "seed, Uncertainty Assessment"
          - "Lumb AB. Nunn's Applied Respiratory Physiology. 8th ed. Elsevier; 2017: the alveolar ventilation equation PACO2 = 0.863 VCO2 / VA, VA = RR (VT - VD) (as quoted in ../shared/reference/README.md, V-1 [S]; the chapter was not read)"
      - parameter: "E_CW"
        output: etCO2
        expected: "+"
        basis: "expert opinion"
        seed_quote: "VT~was chiefly negatively associated with lung and chest-wall elastance $E_L$, $E_{\\mathrm{CW}}$, while airway resistance $R$ became limiting when the time constant $\\tau = R \\cdot C$ approached $T_{\\mathrm{insp}}$."
        reason: "the seed gives the sign on VT only (negative); at a fixed rate a smaller VT lowers alveolar ventilation, which raises alveolar and end-tidal PCO2 by the alveolar ventilation equation"
        sources:
          - "seed, Uncertainty Assessment"
          - "Lumb AB. Nunn's Applied Respiratory Physiology. 8th ed. Elsevier; 2017: the alveolar ventilation equation PACO2 = 0.863 VCO2 / VA, VA = RR (VT - VD) (as quoted in ../shared/reference/README.md, V-1 [S]; the chapter was not read)"
      - parameter: "V_D"
        output: etCO2
        expected: "+"
        basis: "seed"
        seed_quote: "If part of the lung does not participate in gas exchange (alveolar dead space \\vd, end-tidal CO$_2$ \\etco levels rise."
        reason: "stated by the seed; physiology agrees for a series (anatomical) dead space: at fixed VT and rate a larger V_D lowers alveolar ventilation and raises alveolar PCO2"
        sources:
          - "seed, Uncertainty Assessment"
          - "Lumb AB. Nunn's Applied Respiratory Physiology. 8th ed. Elsevier; 2017: the alveolar ventilation equation PACO2 = 0.863 VCO2 / VA, VA = RR (VT - VD) (as quoted in ../shared/reference/README.md, V-1 [S]; the chapter was not read)"
        note: "the seed calls \\vd 'alveolar dead space'; ventcred's V_D is the series (plug-flow) dead space and f_VD the alveolar (ventilated, unperfused) fraction, see f_VD"
      - parameter: "f_VD"
        output: etCO2
        expected: "not stated"
        basis: "none"
        seed_quote: "If part of the lung does not participate in gas exchange (alveolar dead space \\vd, end-tidal CO$_2$ \\etco levels rise."
        reason: "the seed's sentence names \\vd (V_D), though its words 'alveolar dead space' describe f_VD. Physiology texts give opposite effects: gas from unperfused alveoli dilutes the end-tidal sample and widens the arterial-end-tidal gradient (etCO2 falls at a given PaCO2), while at fixed ventilation PaCO2 and the perfused alveoli's PCO2 rise until CO2 output again matches production. No text read gives the net sign of etCO2 in steady state."
        sources:
          - "AARC Clinical Practice Guideline. Capnography/capnometry during mechanical ventilation (2003 update). Respir Care. 2003;48:534-539, as quoted by a secondary page (http://www.sagamigaoka-ac.com/2018/05/09/..., read through the search corpus): 'Normally, the gradient is less than 5 mm Hg; however, it can be increased with deadspace disease such as pulmonary embolism or decreased cardiac output' [S]"
          - "Lumb AB. Nunn's Applied Respiratory Physiology. 8th ed. Elsevier; 2017: the alveolar ventilation equation PACO2 = 0.863 VCO2 / VA, VA = RR (VT - VD) (as quoted in ../shared/reference/README.md, V-1 [S]; the chapter was not read)"
      - parameter: "f_s"
        output: etCO2
        expected: "-"
        basis: "seed"
        seed_quote: "Conversely, higher shunt fraction \\fs or cardiac output $Q$ reduces \\etco."
        reason: "stated by the seed"
        sources:
          - "seed, Uncertainty Assessment"
        conflict: "physiology: with ventilation and CO2 production fixed, the steady-state mean alveolar PCO2 is set by the alveolar ventilation equation whatever the shunt (Lumb AB. Nunn's Applied Respiratory Physiology. 8th ed. Elsevier; 2017: the alveolar ventilation equation PACO2 = 0.863 VCO2 / VA, VA = RR (VT - VD) (as quoted in ../shared/reference/README.md, V-1 [S]; the chapter was not read)); shunt raises PaCO2 a little and widens the arterial-end-tidal gradient, so little or no change of etCO2 would be expected. The seed's sign is kept as the expectation, as the rule of this file says; V-8 should report this pair as disputed."
      - parameter: "Q"
        output: etCO2
        expected: "-"
        basis: "seed"
        seed_quote: "Conversely, higher shunt fraction \\fs or cardiac output $Q$ reduces \\etco."
        reason: "stated by the seed"
        sources:
          - "seed, Uncertainty Assessment"
        conflict: "physiology: a decreased cardiac output increases alveolar dead space and the arterial-end-tidal gradient (AARC Clinical Practice Guideline. Capnography/capnometry during mechanical ventilation (2003 update). Respir Care. 2003;48:534-539, as quoted by a secondary page (http://www.sagamigaoka-ac.com/2018/05/09/..., read through the search corpus): 'Normally, the gradient is less than 5 mm Hg; however, it can be increased with deadspace disease such as pulmonary embolism or decreased cardiac output' [S]), i.e. at a given PaCO2 a LOWER Q lowers etCO2, the opposite sign; in steady state at fixed ventilation and CO2 production the alveolar ventilation equation predicts little change. The seed's sign is kept as the expectation, as the rule of this file says; V-8 should report this pair as disputed."
      - parameter: "MP_t,CO2"
        output: etCO2
        expected: "+"
        basis: "physiology"
        reason: "the seed states no direction; by the alveolar ventilation equation, at fixed alveolar ventilation alveolar PCO2 is proportional to CO2 production"
        sources:
          - "Lumb AB. Nunn's Applied Respiratory Physiology. 8th ed. Elsevier; 2017: the alveolar ventilation equation PACO2 = 0.863 VCO2 / VA, VA = RR (VT - VD) (as quoted in ../shared/reference/README.md, V-1 [S]; the chapter was not read)"
      - parameter: "MP_t,O2"
        output: etCO2
        expected: "none"
        basis: "expert opinion"
        reason: "expert opinion from the alveolar ventilation equation (Lumb AB. Nunn's Applied Respiratory Physiology. 8th ed. Elsevier; 2017: the alveolar ventilation equation PACO2 = 0.863 VCO2 / VA, VA = RR (VT - VD) (as quoted in ../shared/reference/README.md, V-1 [S]; the chapter was not read)): in the study's steady state (fixed ventilation, fixed CO2 production) the mean alveolar PCO2 depends on VCO2 and alveolar ventilation only, so a parameter that changes neither is expected to leave etCO2 unchanged. O2 consumption is a separate input from CO2 production here."
        sources:
          - "Lumb AB. Nunn's Applied Respiratory Physiology. 8th ed. Elsevier; 2017: the alveolar ventilation equation PACO2 = 0.863 VCO2 / VA, VA = RR (VT - VD) (as quoted in ../shared/reference/README.md, V-1 [S]; the chapter was not read)"
      - parameter: "D_L,O2"
        output: etCO2
        expected: "none"
        basis: "expert opinion"
        seed_quote: "\\etco were more variable due to V/Q distributions, diffusion capacity, and blood transport."
        reason: "expert opinion from the alveolar ventilation equation (Lumb AB. Nunn's Applied Respiratory Physiology. 8th ed. Elsevier; 2017: the alveolar ventilation equation PACO2 = 0.863 VCO2 / VA, VA = RR (VT - VD) (as quoted in ../shared/reference/README.md, V-1 [S]; the chapter was not read)): in the study's steady state (fixed ventilation, fixed CO2 production) the mean alveolar PCO2 depends on VCO2 and alveolar ventilation only, so a parameter that changes neither is expected to leave etCO2 unchanged."
        sources:
          - "Lumb AB. Nunn's Applied Respiratory Physiology. 8th ed. Elsevier; 2017: the alveolar ventilation equation PACO2 = 0.863 VCO2 / VA, VA = RR (VT - VD) (as quoted in ../shared/reference/README.md, V-1 [S]; the chapter was not read)"
        conflict: "the seed names diffusion capacity and blood transport as sources of etCO2 variability (no sign); a steady-state effect, if the model shows one, is to be explained, not assumed"
      - parameter: "D_L,CO2"
        output: etCO2
        expected: "none"
        basis: "expert opinion"
        seed_quote: "\\etco were more variable due to V/Q distributions, diffusion capacity, and blood transport."
        reason: "expert opinion from the alveolar ventilation equation (Lumb AB. Nunn's Applied Respiratory Physiology. 8th ed. Elsevier; 2017: the alveolar ventilation equation PACO2 = 0.863 VCO2 / VA, VA = RR (VT - VD) (as quoted in ../shared/reference/README.md, V-1 [S]; the chapter was not read)): in the study's steady state (fixed ventilation, fixed CO2 production) the mean alveolar PCO2 depends on VCO2 and alveolar ventilation only, so a parameter that changes neither is expected to leave etCO2 unchanged."
        sources:
          - "Lumb AB. Nunn's Applied Respiratory Physiology. 8th ed. Elsevier; 2017: the alveolar ventilation equation PACO2 = 0.863 VCO2 / VA, VA = RR (VT - VD) (as quoted in ../shared/reference/README.md, V-1 [S]; the chapter was not read)"
        conflict: "the seed names diffusion capacity and blood transport as sources of etCO2 variability (no sign); a steady-state effect, if the model shows one, is to be explained, not assumed"
      - parameter: "V_c"
        output: etCO2
        expected: "none"
        basis: "expert opinion"
        seed_quote: "\\etco were more variable due to V/Q distributions, diffusion capacity, and blood transport."
        reason: "expert opinion from the alveolar ventilation equation (Lumb AB. Nunn's Applied Respiratory Physiology. 8th ed. Elsevier; 2017: the alveolar ventilation equation PACO2 = 0.863 VCO2 / VA, VA = RR (VT - VD) (as quoted in ../shared/reference/README.md, V-1 [S]; the chapter was not read)): in the study's steady state (fixed ventilation, fixed CO2 production) the mean alveolar PCO2 depends on VCO2 and alveolar ventilation only, so a parameter that changes neither is expected to leave etCO2 unchanged."
        sources:
          - "Lumb AB. Nunn's Applied Respiratory Physiology. 8th ed. Elsevier; 2017: the alveolar ventilation equation PACO2 = 0.863 VCO2 / VA, VA = RR (VT - VD) (as quoted in ../shared/reference/README.md, V-1 [S]; the chapter was not read)"
        conflict: "the seed names diffusion capacity and blood transport as sources of etCO2 variability (no sign); a steady-state effect, if the model shows one, is to be explained, not assumed"
        note: "the model's capillary is quasi-steady, so V_c enters no equation (README, gas_exchange.v_cap)"
      - parameter: "V_B"
        output: etCO2
        expected: "none"
        basis: "expert opinion"
        seed_quote: "\\etco were more variable due to V/Q distributions, diffusion capacity, and blood transport."
        reason: "expert opinion from the alveolar ventilation equation (Lumb AB. Nunn's Applied Respiratory Physiology. 8th ed. Elsevier; 2017: the alveolar ventilation equation PACO2 = 0.863 VCO2 / VA, VA = RR (VT - VD) (as quoted in ../shared/reference/README.md, V-1 [S]; the chapter was not read)): in the study's steady state (fixed ventilation, fixed CO2 production) the mean alveolar PCO2 depends on VCO2 and alveolar ventilation only, so a parameter that changes neither is expected to leave etCO2 unchanged."
        sources:
          - "Lumb AB. Nunn's Applied Respiratory Physiology. 8th ed. Elsevier; 2017: the alveolar ventilation equation PACO2 = 0.863 VCO2 / VA, VA = RR (VT - VD) (as quoted in ../shared/reference/README.md, V-1 [S]; the chapter was not read)"
        conflict: "the seed names diffusion capacity and blood transport as sources of etCO2 variability (no sign); a steady-state effect, if the model shows one, is to be explained, not assumed"
        note: "tissue volume sets how fast the CO2 stores settle; the study notes a residual drift of etCO2 of 0.2-0.3 mmHg per 5 minutes at the nominal patient, so an incomplete equilibration may show as a small direction"
      - parameter: "T_h"
        output: etCO2
        expected: "none"
        basis: "expert opinion"
        seed_quote: "\\etco were more variable due to V/Q distributions, diffusion capacity, and blood transport."
        reason: "expert opinion from the alveolar ventilation equation (Lumb AB. Nunn's Applied Respiratory Physiology. 8th ed. Elsevier; 2017: the alveolar ventilation equation PACO2 = 0.863 VCO2 / VA, VA = RR (VT - VD) (as quoted in ../shared/reference/README.md, V-1 [S]; the chapter was not read)): in the study's steady state (fixed ventilation, fixed CO2 production) the mean alveolar PCO2 depends on VCO2 and alveolar ventilation only, so a parameter that changes neither is expected to leave etCO2 unchanged."
        sources:
          - "Lumb AB. Nunn's Applied Respiratory Physiology. 8th ed. Elsevier; 2017: the alveolar ventilation equation PACO2 = 0.863 VCO2 / VA, VA = RR (VT - VD) (as quoted in ../shared/reference/README.md, V-1 [S]; the chapter was not read)"
        conflict: "the seed names diffusion capacity and blood transport as sources of etCO2 variability (no sign); a steady-state effect, if the model shows one, is to be explained, not assumed"
      - parameter: "sigma_O2"
        output: etCO2
        expected: "none"
        basis: "expert opinion"
        seed_quote: "\\etco were more variable due to V/Q distributions, diffusion capacity, and blood transport."
        reason: "expert opinion from the alveolar ventilation equation (Lumb AB. Nunn's Applied Respiratory Physiology. 8th ed. Elsevier; 2017: the alveolar ventilation equation PACO2 = 0.863 VCO2 / VA, VA = RR (VT - VD) (as quoted in ../shared/reference/README.md, V-1 [S]; the chapter was not read)): in the study's steady state (fixed ventilation, fixed CO2 production) the mean alveolar PCO2 depends on VCO2 and alveolar ventilation only, so a parameter that changes neither is expected to leave etCO2 unchanged."
        sources:
          - "Lumb AB. Nunn's Applied Respiratory Physiology. 8th ed. Elsevier; 2017: the alveolar ventilation equation PACO2 = 0.863 VCO2 / VA, VA = RR (VT - VD) (as quoted in ../shared/reference/README.md, V-1 [S]; the chapter was not read)"
        conflict: "the seed names diffusion capacity and blood transport as sources of etCO2 variability (no sign); a steady-state effect, if the model shows one, is to be explained, not assumed"
      - parameter: "sigma_CO2"
        output: etCO2
        expected: "none"
        basis: "expert opinion"
        seed_quote: "\\etco were more variable due to V/Q distributions, diffusion capacity, and blood transport."
        reason: "expert opinion from the alveolar ventilation equation (Lumb AB. Nunn's Applied Respiratory Physiology. 8th ed. Elsevier; 2017: the alveolar ventilation equation PACO2 = 0.863 VCO2 / VA, VA = RR (VT - VD) (as quoted in ../shared/reference/README.md, V-1 [S]; the chapter was not read)): in the study's steady state (fixed ventilation, fixed CO2 production) the mean alveolar PCO2 depends on VCO2 and alveolar ventilation only, so a parameter that changes neither is expected to leave etCO2 unchanged."
        sources:
          - "Lumb AB. Nunn's Applied Respiratory Physiology. 8th ed. Elsevier; 2017: the alveolar ventilation equation PACO2 = 0.863 VCO2 / VA, VA = RR (VT - VD) (as quoted in ../shared/reference/README.md, V-1 [S]; the chapter was not read)"
        conflict: "the seed names diffusion capacity and blood transport as sources of etCO2 variability (no sign); a steady-state effect, if the model shows one, is to be explained, not assumed"
      - parameter: "FRC"
        output: etCO2
        expected: "not stated"
        basis: "none"
        reason: "the seed states no direction; a larger FRC damps the rise of alveolar PCO2 during expiration (so the end-expiratory reading could be slightly lower) but leaves the mean alveolar PCO2 of the alveolar ventilation equation unchanged; no text read gives the net sign"
        sources:
          - "Lumb AB. Nunn's Applied Respiratory Physiology. 8th ed. Elsevier; 2017: the alveolar ventilation equation PACO2 = 0.863 VCO2 / VA, VA = RR (VT - VD) (as quoted in ../shared/reference/README.md, V-1 [S]; the chapter was not read)"
      - parameter: "delta"
        output: etCO2
        expected: "not stated"
        basis: "none"
        reason: "no source states a direction; delta enters no equation of ventcred (errata E32)"
        sources: []
        note: "unused in the model"
  - study: centre
    file: validation/uq/centre.yaml
    setting: "healthy adult breathing through its respiratory centre on pressure support 10/5 cmH2O; outputs over the last 5 min of 20 min"
    pairs:
      - parameter: "G_C"
        output: RR
        expected: "+"
        basis: "physiology"
        seed_quote: "Breathing is primarily controlled by CO$_2$ levels in the blood (Figure~\\ref{fig:res_SA_UQ_RC}). The amount of air inhaled per breath (tidal volume, \\vt) is fairly stable, while the breathing rate (RR) can vary substantially. Central CO$_2$ sensitivity ($G_\\mathrm{C}$) is the main driver, peripheral CO$_2$ sensitivity ($G_\\mathrm{CO_2}$) has a smaller effect, and oxygen sensitivity ($G_\\mathrm{O_2}$) has minimal impact under normal oxygen conditions."
        reason: "the seed calls G_C 'the main driver' without a sign; a larger CO2 gain raises steady-state ventilation (the steady state of the CO2 control loop is the intersection of the metabolic hyperbola PaCO2 = 0.863 VCO2 / VA with the ventilatory response line; a steeper response (a larger CO2 gain at the same threshold) meets the hyperbola at a higher ventilation and a lower PaCO2 (Lumb AB. Nunn's Applied Respiratory Physiology. 8th ed. Elsevier; 2017: the alveolar ventilation equation PACO2 = 0.863 VCO2 / VA, VA = RR (VT - VD) (as quoted in ../shared/reference/README.md, V-1 [S]; the chapter was not read); the response-line construction is the standard textbook one, not checked in the book)) and both rate and depth rise with chemical drive (Hey 1966); the seed says the rate carries most of the variation"
        sources:
          - "seed, Uncertainty Assessment"
          - "Lumb AB. Nunn's Applied Respiratory Physiology. 8th ed. Elsevier; 2017: the alveolar ventilation equation PACO2 = 0.863 VCO2 / VA, VA = RR (VT - VD) (as quoted in ../shared/reference/README.md, V-1 [S]; the chapter was not read)"
          - "Hey EN, Lloyd BB, Cunningham DJC, Jukes MGM, Bolton DPG. Effects of various respiratory stimuli on the depth and frequency of breathing in man. Respir Physiol. 1966;1(2):193-205 (with chemical stimuli both tidal volume and rate rise, tidal volume first; not checked against the paper)"
      - parameter: "G_C"
        output: VT
        expected: "+"
        basis: "physiology"
        seed_quote: "Breathing is primarily controlled by CO$_2$ levels in the blood (Figure~\\ref{fig:res_SA_UQ_RC}). The amount of air inhaled per breath (tidal volume, \\vt) is fairly stable, while the breathing rate (RR) can vary substantially. Central CO$_2$ sensitivity ($G_\\mathrm{C}$) is the main driver, peripheral CO$_2$ sensitivity ($G_\\mathrm{CO_2}$) has a smaller effect, and oxygen sensitivity ($G_\\mathrm{O_2}$) has minimal impact under normal oxygen conditions."
        reason: "the seed calls G_C 'the main driver' without a sign; both depth and rate rise with chemical drive, depth first (Hey 1966), and under pressure support a larger effort adds to the set pressure"
        sources:
          - "seed, Uncertainty Assessment"
          - "Hey EN, Lloyd BB, Cunningham DJC, Jukes MGM, Bolton DPG. Effects of various respiratory stimuli on the depth and frequency of breathing in man. Respir Physiol. 1966;1(2):193-205 (with chemical stimuli both tidal volume and rate rise, tidal volume first; not checked against the paper)"
        note: "the seed expects VT to be 'fairly stable': a small positive effect"
      - parameter: "G_CO2"
        output: RR
        expected: "+"
        basis: "physiology"
        seed_quote: "Breathing is primarily controlled by CO$_2$ levels in the blood (Figure~\\ref{fig:res_SA_UQ_RC}). The amount of air inhaled per breath (tidal volume, \\vt) is fairly stable, while the breathing rate (RR) can vary substantially. Central CO$_2$ sensitivity ($G_\\mathrm{C}$) is the main driver, peripheral CO$_2$ sensitivity ($G_\\mathrm{CO_2}$) has a smaller effect, and oxygen sensitivity ($G_\\mathrm{O_2}$) has minimal impact under normal oxygen conditions."
        reason: "the seed gives G_CO2 'a smaller effect' without a sign; a larger CO2 gain raises steady-state ventilation (the steady state of the CO2 control loop is the intersection of the metabolic hyperbola PaCO2 = 0.863 VCO2 / VA with the ventilatory response line; a steeper response (a larger CO2 gain at the same threshold) meets the hyperbola at a higher ventilation and a lower PaCO2 (Lumb AB. Nunn's Applied Respiratory Physiology. 8th ed. Elsevier; 2017: the alveolar ventilation equation PACO2 = 0.863 VCO2 / VA, VA = RR (VT - VD) (as quoted in ../shared/reference/README.md, V-1 [S]; the chapter was not read); the response-line construction is the standard textbook one, not checked in the book)) and both rate and depth rise with chemical drive (Hey 1966); the seed says the rate carries most of the variation"
        sources:
          - "seed, Uncertainty Assessment"
          - "Lumb AB. Nunn's Applied Respiratory Physiology. 8th ed. Elsevier; 2017: the alveolar ventilation equation PACO2 = 0.863 VCO2 / VA, VA = RR (VT - VD) (as quoted in ../shared/reference/README.md, V-1 [S]; the chapter was not read)"
          - "Hey EN, Lloyd BB, Cunningham DJC, Jukes MGM, Bolton DPG. Effects of various respiratory stimuli on the depth and frequency of breathing in man. Respir Physiol. 1966;1(2):193-205 (with chemical stimuli both tidal volume and rate rise, tidal volume first; not checked against the paper)"
      - parameter: "G_CO2"
        output: VT
        expected: "+"
        basis: "physiology"
        seed_quote: "Breathing is primarily controlled by CO$_2$ levels in the blood (Figure~\\ref{fig:res_SA_UQ_RC}). The amount of air inhaled per breath (tidal volume, \\vt) is fairly stable, while the breathing rate (RR) can vary substantially. Central CO$_2$ sensitivity ($G_\\mathrm{C}$) is the main driver, peripheral CO$_2$ sensitivity ($G_\\mathrm{CO_2}$) has a smaller effect, and oxygen sensitivity ($G_\\mathrm{O_2}$) has minimal impact under normal oxygen conditions."
        reason: "the seed gives G_CO2 'a smaller effect' without a sign; both depth and rate rise with chemical drive, depth first (Hey 1966), and under pressure support a larger effort adds to the set pressure"
        sources:
          - "seed, Uncertainty Assessment"
          - "Hey EN, Lloyd BB, Cunningham DJC, Jukes MGM, Bolton DPG. Effects of various respiratory stimuli on the depth and frequency of breathing in man. Respir Physiol. 1966;1(2):193-205 (with chemical stimuli both tidal volume and rate rise, tidal volume first; not checked against the paper)"
        note: "the seed expects VT to be 'fairly stable': a small positive effect"
      - parameter: "G_O2"
        output: RR
        expected: "none"
        basis: "seed"
        seed_quote: "Breathing is primarily controlled by CO$_2$ levels in the blood (Figure~\\ref{fig:res_SA_UQ_RC}). The amount of air inhaled per breath (tidal volume, \\vt) is fairly stable, while the breathing rate (RR) can vary substantially. Central CO$_2$ sensitivity ($G_\\mathrm{C}$) is the main driver, peripheral CO$_2$ sensitivity ($G_\\mathrm{CO_2}$) has a smaller effect, and oxygen sensitivity ($G_\\mathrm{O_2}$) has minimal impact under normal oxygen conditions."
        reason: "stated by the seed: minimal impact under normal oxygen conditions (the study patient breathes air with a normal PaO2)"
        sources:
          - "seed, Uncertainty Assessment"
      - parameter: "G_O2"
        output: VT
        expected: "none"
        basis: "seed"
        seed_quote: "Breathing is primarily controlled by CO$_2$ levels in the blood (Figure~\\ref{fig:res_SA_UQ_RC}). The amount of air inhaled per breath (tidal volume, \\vt) is fairly stable, while the breathing rate (RR) can vary substantially. Central CO$_2$ sensitivity ($G_\\mathrm{C}$) is the main driver, peripheral CO$_2$ sensitivity ($G_\\mathrm{CO_2}$) has a smaller effect, and oxygen sensitivity ($G_\\mathrm{O_2}$) has minimal impact under normal oxygen conditions."
        reason: "stated by the seed: minimal impact under normal oxygen conditions (the study patient breathes air with a normal PaO2)"
        sources:
          - "seed, Uncertainty Assessment"
      - parameter: "rho_sed"
        output: VT
        expected: "-"
        basis: "seed"
        seed_quote: "Sedation reduces tidal volume slightly and increases respiratory rate."
        reason: "stated by the seed"
        sources:
          - "seed, Uncertainty Assessment"
      - parameter: "rho_sed"
        output: RR
        expected: "+"
        basis: "seed"
        seed_quote: "Sedation reduces tidal volume slightly and increases respiratory rate."
        reason: "stated by the seed"
        sources:
          - "seed, Uncertainty Assessment"
      - parameter: "rho_resp"
        output: VT
        expected: "-"
        basis: "seed"
        seed_quote: "Increasing the severity of respiratory failure ($\\rho_\\mathrm{resp}$) leads to faster, more effortful breathing but smaller breaths."
        reason: "stated by the seed; physiology agrees (rapid shallow breathing)"
        sources:
          - "seed, Uncertainty Assessment"
          - "Tobin MJ, Perez W, Guenther SM, et al. The pattern of breathing during successful and unsuccessful trials of weaning from mechanical ventilation. Am Rev Respir Dis. 1986;134(6):1111-1118 (rapid shallow breathing in patients failing to wean; not checked against the paper)"
      - parameter: "rho_resp"
        output: RR
        expected: "+"
        basis: "seed"
        seed_quote: "Increasing the severity of respiratory failure ($\\rho_\\mathrm{resp}$) leads to faster, more effortful breathing but smaller breaths."
        reason: "stated by the seed; physiology agrees (rapid shallow breathing)"
        sources:
          - "seed, Uncertainty Assessment"
          - "Tobin MJ, Perez W, Guenther SM, et al. The pattern of breathing during successful and unsuccessful trials of weaning from mechanical ventilation. Am Rev Respir Dis. 1986;134(6):1111-1118 (rapid shallow breathing in patients failing to wean; not checked against the paper)"
      - parameter: "theta_pH,m"
        output: RR
        expected: "not stated"
        basis: "none"
        seed_quote: "Higher CO$_2$ or pH set points ($\\theta_\\mathrm{chem}$) dampen the overall drive to breathe, with minimal effect on tidal volume."
        reason: "the seed's only sentence on set points is attached to theta_chem, which enters no equation (errata E29); read literally for the pH set points it would give RR '-' and VT 'none', but a higher pH set point is a more alkaline target, which a chemoreflex defends by breathing more (RR '+'). The two readings disagree and no physiology text read defines a pH set point, so no sign is expected."
        sources:
          - "seed, Uncertainty Assessment"
      - parameter: "theta_pH,m"
        output: VT
        expected: "not stated"
        basis: "none"
        seed_quote: "Higher CO$_2$ or pH set points ($\\theta_\\mathrm{chem}$) dampen the overall drive to breathe, with minimal effect on tidal volume."
        reason: "the seed's only sentence on set points is attached to theta_chem, which enters no equation (errata E29); read literally for the pH set points it would give RR '-' and VT 'none', but a higher pH set point is a more alkaline target, which a chemoreflex defends by breathing more (RR '+'). The two readings disagree and no physiology text read defines a pH set point, so no sign is expected."
        sources:
          - "seed, Uncertainty Assessment"
      - parameter: "theta_pH,a"
        output: RR
        expected: "not stated"
        basis: "none"
        seed_quote: "Higher CO$_2$ or pH set points ($\\theta_\\mathrm{chem}$) dampen the overall drive to breathe, with minimal effect on tidal volume."
        reason: "the seed's only sentence on set points is attached to theta_chem, which enters no equation (errata E29); read literally for the pH set points it would give RR '-' and VT 'none', but a higher pH set point is a more alkaline target, which a chemoreflex defends by breathing more (RR '+'). The two readings disagree and no physiology text read defines a pH set point, so no sign is expected."
        sources:
          - "seed, Uncertainty Assessment"
        note: "in ventcred theta_pH,a acts only through G_CO2,pH, which is 0 (errata E25), so the model cannot show a direction for it"
      - parameter: "theta_pH,a"
        output: VT
        expected: "not stated"
        basis: "none"
        seed_quote: "Higher CO$_2$ or pH set points ($\\theta_\\mathrm{chem}$) dampen the overall drive to breathe, with minimal effect on tidal volume."
        reason: "the seed's only sentence on set points is attached to theta_chem, which enters no equation (errata E29); read literally for the pH set points it would give RR '-' and VT 'none', but a higher pH set point is a more alkaline target, which a chemoreflex defends by breathing more (RR '+'). The two readings disagree and no physiology text read defines a pH set point, so no sign is expected."
        sources:
          - "seed, Uncertainty Assessment"
        note: "in ventcred theta_pH,a acts only through G_CO2,pH, which is 0 (errata E25), so the model cannot show a direction for it"
    excluded:
      - parameter: theta_chem
        reason: "in the seed's x_RC but in no equation of the seed or of ventcred (errata E29); the UQ study lists it as unused"
