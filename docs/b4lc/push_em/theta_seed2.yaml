# spinet optimize networks/b4lc.yaml --method em: θ after 11 updates (converged)
push_recovery.hip.w0: 2.431837353007226
push_recovery.hip.w1: 8.373998845381667
push_recovery.hip.w2: -27.49347461301537
push_recovery.hip.w3: 17.331878420566046
push_recovery.hip.w4: -20.716193721965396
push_recovery.knee.w0: -4.389335700476717
push_recovery.knee.w1: 26.987545595028667
push_recovery.knee.w2: 0.274692266809064
push_recovery.knee.w3: -5.060118577461929
push_recovery.knee.w4: 9.569614785123841
push_recovery.ankle.w0: 14.010332744004971
push_recovery.ankle.w1: 10.452477274068844
push_recovery.ankle.w2: -12.662458805766915
push_recovery.ankle.w3: 0.17415478341883264
push_recovery.ankle.w4: -2.072790047154185
