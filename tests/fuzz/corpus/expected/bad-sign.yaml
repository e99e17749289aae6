ventcred: expected-directions
studies:
  - study: tiny
    pairs:
      - {parameter: E_L, output: VT, expected: "-", basis: seed, sources: [a]}
      - {parameter: V_D, output: VT, expected: not stated, basis: none, sources: []}
  - study: other
    pairs:
      - {parameter: E_L, output: VT, expected: down, basis: s, sources: [a]}
