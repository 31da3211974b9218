# SPDX-License-Identifier: GPL-3.0-or-later
# NEVER RUN (no Julia where it was written). Run with
#   GRANULARGAS_LIB=/path/to/libgranulargas.so julia --project=bindings/julia bindings/julia/test/runtests.jl
# and compare examples/reference.jl's output with gg_reference_scenario's
# (bindings/fortran/tests/compare_reference.py C_PROGRAM julia --project=... examples/reference.jl).
using Test, GranularGas
const GG = GranularGas

@testset "layouts" begin
    @test sizeof(Config) == 248
    @test sizeof(Stats) == 168
    @test sizeof(GG.MeasureDef) == 144
    @test sizeof(Fit) == 88
    @test sizeof(CollisionEvent) == 56
    @test sizeof(CollisionDetail) == 168
    @test sizeof(WallEvent) == 88
    @test isbitstype(CollisionEvent) && isbitstype(CollisionDetail) && isbitstype(KickEvent) && isbitstype(WallEvent)
end

@testset "errors" begin
    @test version() >= v"0.2.0"
    err = try
        Sim(Config(restitution = 1.5)); nothing
    catch e
        e
    end
    @test err isa GranularGasError && err.status == GG.GG_ERR_OUT_OF_RANGE && occursin("restitution", err.message)
    @test_throws GranularGasError Sim(Config(rotation_draws = Int32(2)))
    keyed = Sim(Config(n_particles = 256, rotation_draws = GG.GG_ROTATION_DRAWS_KEYED))
    @test config(keyed).rotation_draws == GG.GG_ROTATION_DRAWS_KEYED
    close(keyed)
    s = Sim(Config(n_particles = 256))
    @test_throws GranularGasError advance_until!(s, -1.0)
    @test !isempty(last_error(s))
    close(s)
    @test_throws GranularGasError stats(s)
end

@testset "observers" begin
    s = Sim(Config(n_particles = 256, mass = 2.0))
    seen = Ref(0); kicks = Ref(0); samples = Ref(0); details = Ref(0)
    kept = CollisionEvent[]
    observe_collisions!(ev -> (seen[] += length(ev); append!(kept, ev); :continue), s; batch = 64)
    observe_collision_details!(ev -> (details[] += length(ev); nothing), s; batch = 5, copy = true)
    observe_kicks!(ev -> (kicks[] += length(ev); nothing), s)
    observe_samples!((sim, sample) -> (samples[] += 1; @test size(positions(sim)) == (2, 256); nothing), s;
                     interval = 0.1)
    @test advance_until!(s, 0.5)
    st = stats(s)
    @test seen[] == st.collisions == details[] == length(kept)
    @test kicks[] == st.kicks == 250
    @test samples[] == 6
    @test abs(st.initial_kinetic_energy + st.energy_injected - st.energy_dissipated - st.kinetic_energy) <
          1e-12 * st.kinetic_energy
    # An exception in a callback stops the run and comes back from the advance call.
    id = observe_collisions!(ev -> error("boom"), s)
    err = try
        advance_time!(s, 1.0); nothing
    catch e
        e
    end
    @test err isa CallbackError && occursin("boom", sprint(showerror, err))
    remove_observer!(s, id)
    stopper = observe_collisions!(ev -> :stop, s)
    @test advance_time!(s, 1.0) == false
    remove_observer!(s, stopper)
end

@testset "state and checkpoints" begin
    s = Sim(Config(n_particles = 128))
    advance_time!(s, 0.2)
    v = velocities(s)
    set_velocities!(s, 2 .* v)
    @test velocities(s) == 2 .* v
    xy = positions(s); xy[:, 2] = xy[:, 1]
    @test_throws GranularGasError set_positions!(s, xy)
    @test validate(s) < GG.GG_OVERLAP_TOLERANCE
    m = collision_model(s); m.restitution = 0.9
    set_collision_model!(s, m)
    @test config(s).restitution == 0.9
    copy_ = load_buffer(save_buffer(s))
    advance_collisions!(s, 1000); advance_collisions!(copy_, 1000)
    @test stats(s).time == stats(copy_).time
    sub_xy, sub_v = disks(s, 3, 2)
    @test sub_xy == positions(s)[:, 4:5]
end

@testset "measurements and fits" begin
    s = Sim(Config(n_particles = 256))
    e = Measure(s, :energy; interval = 0.02)
    advance_time!(s, 2.0)
    @test length(result(e, "energy")) == 101
    @test scalar(e, "tau") > 0
    @test "energy" in result_names(e)
    @test_throws GranularGasError scalar(e, "no such result")
    d = Measure(Config(n_particles = 256), :collision_rate)
    feed_collisions!(d, [CollisionEvent(0.1k, 0, 1, 0.5, 0.5, 0.01, 1e-5) for k in 1:3])
    @test !isempty(result(d, "count"))
    eps = [0.1, 0.3, 0.5, 0.7, 0.9]
    f = fit_collision_rate(eps, 2 .+ 3 ./ (1 .- eps) .^ 0.5)
    @test abs(f.params[3] - 0.5) < 1e-6
end

@testset "mixtures, pair restitutions, records and the host law" begin
    c = Config(n_particles = 200, area_fraction = 0.15, restitution = 0.9, tangential_restitution = 0.5, seed = 11)
    s = mixture(c; counts = [150, 50], diameters = [1.0, 1.5], masses = [1.0, 3.0])
    @test species_count(s) == 2
    sp = species(s)
    @test sp == vcat(zeros(Int32, 150), ones(Int32, 50))
    @test_throws GranularGasError mixture(c; counts = [150, 50], masses = [1.0])
    @test_throws GranularGasError mixture(c; species = zeros(Int32, 10))
    @test pair_restitution(s, 0, 1) == 0.9
    set_pair_restitution!(s, 1, 0, 0.6)
    @test pair_restitution(s, 0, 1) == pair_restitution(s, 1, 0) == 0.6
    err = try
        set_pair_restitution!(s, 0, 1, 1.5); nothing
    catch e
        e
    end
    @test err isa GranularGasError && err.status == GG.GG_ERR_OUT_OF_RANGE && pair_restitution(s, 0, 1) == 0.6
    @test_throws GranularGasError pair_restitution(s, 0, 2)
    r = [species_info(s, k).diameter / 2 for k in 0:1]
    bad = Ref(0); cross = Ref(0)
    observe_collision_records!(s; batch = 16) do records
        for x in records
            d = x.detail
            a, b = x.species_i + 1, x.species_j + 1
            (x.species_i == sp[d.event.i+1] && x.species_j == sp[d.event.j+1]) || (bad[] += 1; continue)
            a != b && (cross[] += 1)
            e = d.flags & UInt32(GG.GG_COLLISION_TC_ELASTIC) != 0 ? 1.0 : (a == b ? 0.9 : 0.6)
            (d.restitution == e && x.tangential_restitution == 0.5) || (bad[] += 1)
            gt = -d.normal[2] * (d.vi_before[1] - d.vj_before[1]) + d.normal[1] * (d.vi_before[2] - d.vj_before[2]) +
                 r[a] * x.wi_before + r[b] * x.wj_before
            abs(gt - x.contact_tangential_speed) <= 1e-9 * abs(gt) || (bad[] += 1)
        end
    end
    advance_collisions!(s, 3000)
    @test bad[] == 0 && cross[] > 100
    close(s)

    # The host's law: e and beta from Julia; bad answers and exceptions refused.
    hc = deepcopy(c)
    hc.restitution_law = GG.GG_RESTITUTION_HOST
    h = mixture(hc; counts = [150, 50], diameters = [1.0, 1.5])
    @test_throws GranularGasError advance_collisions!(h, 10)
    answer = Ref{Any}((0.7, 0.2))
    calls = Ref(0)
    set_restitution_law!(h) do impact, e, beta
        calls[] += 1
        answer[] isa Exception && throw(answer[])
        return answer[]
    end
    advance_collisions!(h, 2000)
    @test calls[] == 2000
    for bad_answer in (NaN, 1.5, (0.7, 2.0))
        answer[] = bad_answer
        n = stats(h).collisions
        err = try
            advance_collisions!(h, 100); nothing
        catch e
            e
        end
        @test err isa GranularGasError && err.status == GG.GG_ERR_CALLBACK_FAILED && stats(h).collisions == n
    end
    answer[] = ErrorException("law")
    @test_throws CallbackError advance_collisions!(h, 100)
    answer[] = (0.7, 0.2)
    advance_collisions!(h, 1000)
    set_restitution_law!(nothing, h)
    @test_throws GranularGasError advance_collisions!(h, 10)
    close(h)
end

@testset "walls, gravity and wall events" begin
    # A channel (walls in y) under gravity whose floor vibrates.
    c = Config(n_particles = 100, area_fraction = 0.1, restitution = 0.9, rotation_max = 0.0,
               drive = GG.GG_DRIVE_NONE, init_kT = 0.5, seed = 11, boundary_y = GG.GG_BOUNDARY_WALLS,
               wall_restitution = 0.8, wall_elastic_speed = 0.05, gravity_y = -1.0,
               vibrating_wall = GG.GG_WALL_Y_LOW, vibration_amplitude = 0.005, vibration_frequency = 100.0,
               vibration_phase = 0.3)
    s = Sim(c)
    s0 = stats(s)
    events = WallEvent[]
    observe_wall_collisions!(ev -> (append!(events, ev); nothing), s; batch = 16)
    advance_time!(s, 10.0)
    st = stats(s)
    @test length(events) == st.wall_collisions - s0.wall_collisions > 500
    @test all(e -> e.wall in (GG.GG_WALL_Y_LOW, GG.GG_WALL_Y_HIGH), events)
    @test all(e -> (e.wall == GG.GG_WALL_Y_LOW) == (e.flags & UInt32(GG.GG_WALL_EVENT_MOVING) != 0), events)
    @test all(e -> abs(e.wall_velocity) <= c.vibration_amplitude * c.vibration_frequency, events)
    # The sawtooth path: the floor's events at the ramp's velocity A omega / pi.
    saw = Sim(Config(n_particles = 100, area_fraction = 0.1, restitution = 0.9, rotation_max = 0.0,
                     drive = GG.GG_DRIVE_NONE, init_kT = 0.5, seed = 11, boundary_y = GG.GG_BOUNDARY_WALLS,
                     gravity_y = -1.0, vibrating_wall = GG.GG_WALL_Y_LOW, vibration_amplitude = 0.005,
                     vibration_frequency = 100.0, vibration_path = GG.GG_VIBRATION_SAWTOOTH))
    @test config(saw).vibration_path == GG.GG_VIBRATION_SAWTOOTH
    saw_events = WallEvent[]
    observe_wall_collisions!(ev -> (append!(saw_events, ev); nothing), saw; batch = 16)
    advance_time!(saw, 2.0)
    @test all(e -> e.wall != GG.GG_WALL_Y_LOW || isapprox(e.wall_velocity, 0.5 / pi; rtol = 1e-14), saw_events)
    @test isapprox(sum(e -> e.energy_dissipated, events), st.energy_dissipated_walls; rtol = 1e-12)
    @test isapprox(sum(e -> e.energy_injected, events), st.energy_injected_walls; rtol = 1e-12)
    e0 = s0.kinetic_energy + s0.potential_energy
    @test abs(st.energy_injected - st.energy_dissipated - (st.kinetic_energy + st.potential_energy - e0)) <=
          1e-9 * st.energy_injected
    close(s)
    err = try
        Sim(Config(boundary_y = GG.GG_BOUNDARY_WALLS, gravity_x = 1.0)); nothing
    catch e
        e
    end
    @test err isa GranularGasError && err.status == GG.GG_ERR_INVALID_ARGUMENT && occursin("gravity_x", err.message)
    # Rough walls (beta_w = 0.4): the contact point's tangential velocity
    # v_t + r w is reversed times beta_w, the balance closes with the spins.
    @test Config().wall_tangential_restitution == -1.0
    c.wall_tangential_restitution = 0.4
    s = Sim(c)
    r = 0.5 * config(s).diameter
    s0 = stats(s)
    events = WallEvent[]
    observe_wall_collisions!(ev -> (append!(events, ev); nothing), s; batch = 16)
    advance_time!(s, 10.0)
    st = stats(s)
    @test length(events) > 500 && all(e -> e.tangential_restitution == 0.4, events)
    @test all(e -> isapprox(e.tangential_velocity_after + r * e.spin_after,
                            -0.4 * (e.tangential_velocity_before + r * e.spin_before); atol = 1e-12), events)
    e0 = s0.kinetic_energy + s0.potential_energy + s0.rotational_energy
    @test abs(st.energy_injected - st.energy_dissipated -
              (st.kinetic_energy + st.potential_energy + st.rotational_energy - e0)) <= 1e-9 * st.energy_injected
    close(s)
    err = try
        Sim(Config(boundary_y = GG.GG_BOUNDARY_WALLS, wall_tangential_restitution = 2.0)); nothing
    catch e
        e
    end
    @test err isa GranularGasError && err.status == GG.GG_ERR_OUT_OF_RANGE &&
          occursin("wall_tangential_restitution", err.message)
end

@testset "a sheared gas" begin
    # An elastic gas started in the imposed flow gamma_dot (y - L/2) of the unit box gains exactly the
    # boundary's work; its stress is symmetric with P_yx < 0; its velocity profile, averaged over 40
    # readings, has the slope gamma_dot to 15 %.
    gamma = 1.0
    c = Config(n_particles = 400, area_fraction = 0.2, restitution = 1.0, rotation_max = 0.0,
               drive = GG.GG_DRIVE_NONE, shear_rate = gamma, init_kT = 0.01, seed = 31)
    s = Sim(c)
    @test config(s).shear_rate == gamma
    xy, v = positions(s), velocities(s)
    v[1, :] .+= gamma .* (xy[2, :] .- 0.5)
    set_velocities!(s, v)
    e0 = stats(s).kinetic_energy
    reset_shear_stress!(s)
    bins = 8
    y = ((1:bins) .- 0.5) ./ bins .- 0.5
    slope = 0.0
    for _ in 1:40
        advance_time!(s, 0.05)
        u, counts = velocity_profile(s, bins)
        @test size(u) == (2, bins) && sum(counts) == 400
        slope += sum(y .* u[1, :]) / sum(y .^ 2) / 40
    end
    p, st = shear_stress(s), stats(s)
    @test p.shear_rate == gamma && p.work == st.energy_injected_shear > 0
    @test abs(st.kinetic_energy - e0 - p.work) < 1e-9 * st.kinetic_energy
    @test p.kinetic[2] == p.kinetic[3] && isapprox(p.collisional[2], p.collisional[3]; rtol = 1e-12)
    @test pressure(p)[3] < 0
    @test abs(slope / gamma - 1) < 0.15
    reset_shear_stress!(s)
    r = shear_stress(s)
    @test r.since == r.time && r.collisions == 0
    close(s)
    u = Sim(Config(drive = GG.GG_DRIVE_NONE))
    @test_throws GranularGasError shear_stress(u)
    @test_throws GranularGasError velocity_profile(u, 0)
    close(u)
    err = try
        Sim(Config(drive = GG.GG_DRIVE_NONE, shear_rate = 1.0, boundary_y = GG.GG_BOUNDARY_WALLS)); nothing
    catch e
        e
    end
    @test err isa GranularGasError && err.status == GG.GG_ERR_INVALID_ARGUMENT && occursin("shear_rate", err.message)
end
