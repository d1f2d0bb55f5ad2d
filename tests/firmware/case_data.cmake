# The firmware test cases' captures (make_capture arguments: sample rate,
# samples, seed, frequency:x:y per emitter) and receiver configurations (the
# firmware's key=value words), for cases.cmake (host board, QEMU) and the
# virtual NUCLEO-G474RE's cases (firmware/boards/stm32g474).
set(vlp_fw_three "1000000 65536 11 50000:0.30:-0.20 70000:-0.50:0.10 90000:0.05:0.60")
set(vlp_fw_three_cfg "fs=1000000 window=1000 emitter=1:50000 emitter=2:70000 emitter=3:90000 psd_mm=9.0")
set(vlp_fw_eight "1000000 65536 12 50000:0.1:0.1 60000:-0.2:0.3 70000:0.3:-0.4 80000:-0.4:-0.1 90000:0.5:0.2 100000:-0.6:0.0 110000:0.7:-0.7 120000:0.0:0.8")
# Eight emitters at 1 MS/s: the interference test (K^2 complex products per
# window) does not fit the STM32G474's block deadline there; it is off.
set(vlp_fw_eight_cfg "interference=off taper=0.25 fs=1000000 window=2048 emitter=1:50000 emitter=2:60000 emitter=3:70000 emitter=4:80000 emitter=5:90000 emitter=6:100000 emitter=7:110000 emitter=8:120000 psd_mm=9.0")
set(vlp_fw_lab "100000 40960 13 6000:0.2:0.2 8000:-0.3:0.1 10000:0.1:-0.5")
set(vlp_fw_lab_cfg "taper=0 fs=100000 window=4096 emitter=11:6000 emitter=12:8000 emitter=13:10000 psd_x_mm=9.0 psd_y_mm=9.0 adc_bits=12")
# An odd window: chunk positions go odd, the MCU kernel's unaligned path.
set(vlp_fw_odd_cfg "fs=1000000 window=999 emitter=1:50000 emitter=2:70000 emitter=3:90000 psd_mm=9.0")
# A 9-bit ADC's rails (-256, 255) inside the capture's range (-410..485): both clip.
set(vlp_fw_clip_cfg "fs=1000000 window=1000 emitter=1:50000 emitter=2:70000 emitter=3:90000 psd_mm=9.0 adc_bits=9")
# The estimator and both thresholds set from the words: about half the rows
# fall below them (fw_case checks both kinds are there).
set(vlp_fw_threshold_cfg "${vlp_fw_three_cfg} estimator=magnitude min_snr_db=29.7 min_amplitude_lsb=500.1")
# Faults the receiver must flag: emitter 2's spot off the PSD at y = 1.2 L_y/2,
# x = 0 (flag 16 off_psd; make_capture's X:Y split each anode pair, and
# eqs. (1)-(2) give x = (X - Y)/2, y = (X + Y)/2 of them: 1.2:1.2), emitter 4 at 130 kHz configured but dark (flag 32
# not_detected, from the default detection_pfa), and a foreign tone 0.8 bins
# above emitter 3 (90.8 kHz, not configured: flag 64 interference on emitter
# 3); fw_case checks every row of those three is flagged and no row of the
# others.
set(vlp_fw_faults "1000000 65536 14 50000:0.30:-0.20 70000:1.2:1.2 90000:0.05:0.60 90800:-0.6:0.9")
set(vlp_fw_faults_cfg "${vlp_fw_three_cfg} emitter=4:130000")
set(vlp_fw_faults_flagged --flagged 2:16 --flagged 4:32 --flagged 3:64)
