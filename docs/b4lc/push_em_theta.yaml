# spinet optimize networks/b4lc.yaml --method em: θ after 24 updates (converged)
push_recovery.hip.w0: -1.4386652459679095
push_recovery.hip.w1: -5.441697555760796
push_recovery.hip.w2: -0.7755902455413856
push_recovery.hip.w3: -10.763154429515145
push_recovery.hip.w4: 6.463111095458656
push_recovery.knee.w0: 3.7983735469223032
push_recovery.knee.w1: 1.0347072061743743
push_recovery.knee.w2: 9.833742960230003
push_recovery.knee.w3: -0.4339799511058315
push_recovery.knee.w4: 26.216806611845875
push_recovery.ankle.w0: 14.8399230395227
push_recovery.ankle.w1: -1.0662877559289057
push_recovery.ankle.w2: 7.8737907632543545
push_recovery.ankle.w3: -1.2769631420604566
push_recovery.ankle.w4: 2.500955129485733
