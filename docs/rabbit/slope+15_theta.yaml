# The quadruped's gait for seed 001's +15° scenario (E3; the seed gives no μ for it):
# PI²-WG's θ at +15°, learned by (μ 0.75 is our choice, quadruped.yaml's default)
#   bash scripts/quadruped_pi2.sh slope+15
# (the script's defaults: stages of 1.5° from +1.5° up to +15°, each 30 updates of 8 s rollouts,
# ρ 1e-3 → 1e-4, the speed-only cost, no lean; 32 min on 2 cores; this is stage 9's θ (stages count from 0), learned
# again in Dec 2026 and the same run as docs/rabbit.md's PI² table: 158 steps in 80 s,
# 0.421 m/s). Use:
#   spinet run networks/quadruped.yaml --set "slope=15 deg" --set-file scripts/quadruped_pi2/E3.yaml \
#     --set-file docs/rabbit/slope+15_theta.yaml --duration 80s
# spinet optimize networks/quadruped.yaml --method pi2: θ after 30 updates
vc1.b1.coefficients[0]: 3.529954499144385 rad
vc1.b1.coefficients[1]: 3.5875620694656822 rad
vc1.b1.coefficients[2]: 3.285839964202734 rad
vc1.b1.coefficients[3]: 3.3365802203195964 rad
vc1.b1.coefficients[4]: 2.7505917591301587 rad
vc1.b1.coefficients[5]: 2.8351214279084225 rad
vc1.b1.coefficients[6]: 3.0269415920482037 rad
vc1.b2.coefficients[0]: 3.186402796555119 rad
vc1.b2.coefficients[1]: 3.275309929383458 rad
vc1.b2.coefficients[2]: 3.0668308216199027 rad
vc1.b2.coefficients[3]: 3.2164106612116954 rad
vc1.b2.coefficients[4]: 2.9474840209220283 rad
vc1.b2.coefficients[5]: 3.4492163437765253 rad
vc1.b2.coefficients[6]: 3.613552030003445 rad
vc1.b3.coefficients[0]: 0.30912994449251335 rad
vc1.b3.coefficients[1]: 0.36796578149753206 rad
vc1.b3.coefficients[2]: 0.5026213605631717 rad
vc1.b3.coefficients[3]: 0.44649499704883544 rad
vc1.b3.coefficients[4]: 0.3506762184116007 rad
vc1.b3.coefficients[5]: 0.2335944602730721 rad
vc1.b3.coefficients[6]: 0.24303563624948468 rad
vc1.b4.coefficients[0]: 0.2852876308410105 rad
vc1.b4.coefficients[1]: 0.6521930838293882 rad
vc1.b4.coefficients[2]: 0.9877343541792162 rad
vc1.b4.coefficients[3]: 0.9360037302303347 rad
vc1.b4.coefficients[4]: 1.475226581277399 rad
vc1.b4.coefficients[5]: 1.0140202482525147 rad
vc1.b4.coefficients[6]: 0.7097042027148662 rad
vc2.b1.coefficients[0]: 3.547595482446161 rad
vc2.b1.coefficients[1]: 3.688895771335314 rad
vc2.b1.coefficients[2]: 3.5168110270589654 rad
vc2.b1.coefficients[3]: 3.59690567293523 rad
vc2.b1.coefficients[4]: 3.035725483132963 rad
vc2.b1.coefficients[5]: 3.0342736011973037 rad
vc2.b1.coefficients[6]: 2.975959868864589 rad
vc2.b2.coefficients[0]: 3.105132885270123 rad
vc2.b2.coefficients[1]: 3.188849861163944 rad
vc2.b2.coefficients[2]: 3.0591584627477495 rad
vc2.b2.coefficients[3]: 3.282990672237574 rad
vc2.b2.coefficients[4]: 2.9985624431447504 rad
vc2.b2.coefficients[5]: 3.4780896686775016 rad
vc2.b2.coefficients[6]: 3.677577182665111 rad
vc2.b3.coefficients[0]: 0.31507378445754763 rad
vc2.b3.coefficients[1]: 0.3172715050791871 rad
vc2.b3.coefficients[2]: 0.41220359406575746 rad
vc2.b3.coefficients[3]: 0.3406012236268977 rad
vc2.b3.coefficients[4]: 0.27302622893881906 rad
vc2.b3.coefficients[5]: 0.17002137597376954 rad
vc2.b3.coefficients[6]: 0.3022527844970525 rad
vc2.b4.coefficients[0]: 0.1772085076657013 rad
vc2.b4.coefficients[1]: 0.15979408570490575 rad
vc2.b4.coefficients[2]: 0.1874267300759822 rad
vc2.b4.coefficients[3]: 0.1626802717057225 rad
vc2.b4.coefficients[4]: 0.944278645910593 rad
vc2.b4.coefficients[5]: 0.9423900787747178 rad
vc2.b4.coefficients[6]: 0.6644493332413993 rad
