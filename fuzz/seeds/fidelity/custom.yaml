# A fidelity file: a profile to start from, then overrides per section.
profile: harsh
world: environment
depth:
  sigma_0_m: 0.002
  sigma_per_m2: 0.0019
  sigma_z0_m: 0.4
  sigma_angle_m: 0.0001
  dropout_angle_start_deg: 60
  dropout_angle_full_deg: 85
  dropout_range_start_m: 3.5
landmarks:
  noise: stereo
  focal_px: 460
  baseline_m: 0.11
  disparity_sigma_px: 0.5
  pixel_sigma_px: 1.0
matching:
  match: words
  vocabulary_textured: 5000
  vocabulary_sparse: 400
  wallpaper_density_per_m2: 0.3
  pattern_period_m: 2.0
  pattern_cell_m: 0.5
  view_bin_deg: 30
  gate_sigmas: 3
  gate_min_m: 1
drift:
  gyro_bias_deg_per_h: 10
  gyro_bias_walk_deg_per_h_sqrt_s: 0.5
  scale_error_sigma: 0.01
  believed_noise_share: 0.8
  white_noise_scale: 1.5
  vertical_noise_scale: 0.5
divergence:
  detector: observed
  spurious_tracks_mean: 2
  observed_min_tracked: 6
  observed_min_duration_s: 12
  innovation_alarm_m: 5
