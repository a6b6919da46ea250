// Moments unit: m10 and m01 of the radius-15 disc on RB1 (the 31x31 window around a corner), as
// disc_moments() computes them, folded by C: a feature takes C clocks, a slice of the disc's
// lines each, and the unit takes a new feature every C clocks. Two identical axes: m01 sums
// RB1's rows, m10 the columns of its transpose.
//
// An axis: the sum over the 31 lines l of the disc of (l - 15) times the sum of the disc's
// pixels on line l (by the disc's symmetry, OpenCV's umax table, the same for rows and columns).
// Folded by C: in clock k of a feature (k = 0..C-1) slot j (j = 0..G-1, G = ceil(31/C)) carries
// line l = jC + k. Each of a slot's 31 positions takes its pixel through a C:1 multiplexer from
// the lines of the slot's band jC..jC+C-1 (0 where the line has no disc pixel there; a position
// no line of the band covers is no input), and a tree over the covered positions, each addition
// a carry-chain adder (carry_adder.v), sums them into the slot's register (stage 1). Stage 2
// weights the slots and accumulates the feature's C slices:
//   sum_j (jC - 15 + k) L_j = sum_j (jC - 15) L_j + k sum_j L_j.
// Everything is computed modulo 2^MW: the whole sum fits MW signed bits, so it comes out exact.
//
// RB1 must hold the feature's window from the clock the unit takes it (in_valid and in_ready)
// through the C - 1 clocks after. LATENCY = C + 1 clocks from in_valid to out_valid: C clocks
// of stage 1 (a slice's line sums into registers), then stage 2 adds the last slice into the
// accumulators that are the outputs. out_valid is high one clock a feature.
`default_nettype none
module moments_unit #(
    parameter integer C  = 1,                       // clocks a feature (moments.cycles_per_feature)
    parameter integer MW = 21,                      // moment ports, two's complement
    parameter integer KW = (C > 1) ? $clog2(C) : 1  // slice index bits (derived)
) (
    input  wire               clk,
    input  wire               rst,        // synchronous; returns to idle
    input  wire               in_valid,
    output wire               in_ready,   // the unit takes the window at this clock's edge
    input  wire [31*31*8-1:0] rb1,        // pixel (u, v), u, v = -15..15: bits (31 (v+15) + u+15) 8 +: 8
    output reg                out_valid,
    output wire [MW-1:0]      m10,
    output wire [MW-1:0]      m01
);
    localparam integer G  = (31 + C - 1) / C;  // slots
    localparam integer SW = 13;                // a line of up to 31 pixels: 31 x 255 < 2^13
    localparam integer LV = 5;                 // tree levels: 31 -> 16 -> 8 -> 4 -> 2 -> 1

    // Half-width of the disc on line l (-1: beyond the disc): OpenCV's umax for patch size 31.
    function integer half_width(input integer l);
        integer a;
        begin
            a = (l < 15) ? 15 - l : l - 15;
            case (a)
                0, 1, 2, 3: half_width = 15;
                4, 5, 6: half_width = 14;
                7, 8: half_width = 13;
                9: half_width = 12;
                10: half_width = 11;
                11: half_width = 10;
                12: half_width = 9;
                13: half_width = 8;
                14: half_width = 6;
                15: half_width = 3;
                default: half_width = -1;
            endcase
        end
    endfunction
    function in_disc(input integer l, input integer p);
        in_disc = l < 31 && ((p < 15) ? 15 - p : p - 15) <= half_width(l);
    endfunction
    // Half-width the band of slot j covers: its line nearest the centre's (the disc narrows away
    // from it), so its positions are 15 - H .. 15 + H, the leaves of the slot's tree.
    function integer band_half(input integer j);
        integer lo, hi;
        begin
            lo = j * C;
            hi = (j * C + C - 1 < 30) ? j * C + C - 1 : 30;
            band_half = half_width((hi < 15) ? hi : (lo > 15) ? lo : 15);
        end
    endfunction

    wire [KW-1:0] k0;  // the slice read this clock
    wire step;         // a slice is read this clock
    generate
        if (C == 1) begin : unfolded
            assign in_ready = 1'b1;
            assign step = in_valid;
            assign k0 = {KW{1'b0}};
        end else begin : folded
            reg [KW-1:0] left;  // slices of the taken feature still to read
            assign in_ready = left == {KW{1'b0}};
            wire take = in_valid && in_ready;
            assign step = take || !in_ready;
            assign k0 = take ? {KW{1'b0}} : C[KW-1:0] - left;
            always @(posedge clk)
                if (rst) left <= {KW{1'b0}};
                else if (take) left <= C[KW-1:0] - 1'b1;
                else if (!in_ready) left <= left - 1'b1;
        end
    endgenerate

    reg step1;
    reg [KW-1:0] k1;
    always @(posedge clk) begin
        step1 <= !rst && step;
        k1 <= k0;
        out_valid <= !rst && step1 && k1 == C[KW-1:0] - 1'b1;
    end

    wire [31*31*8-1:0] rb1_t;  // RB1 transposed: columns as lines
    genvar u, v;
    generate
        for (v = 0; v < 31; v = v + 1) begin : row
            for (u = 0; u < 31; u = u + 1) begin : col
                assign rb1_t[8*(31*u+v)+:8] = rb1[8*(31*v+u)+:8];
            end
        end
    endgenerate

    // The axes: x = 0 sums RB1's rows into m01, x = 1 its columns into m10.
    genvar x, j, p, kk, t, i;
    generate
        for (x = 0; x < 2; x = x + 1) begin : axis
            wire [31*31*8-1:0] win = x == 0 ? rb1 : rb1_t;  // line l, position p: bits (31 l + p) 8 +: 8
            reg [MW-1:0] moment;
            reg [SW-1:0] lsum[0:G-1];  // stage 1: the slots' line sums
            for (j = 0; j < G; j = j + 1) begin : slot
                localparam integer H = band_half(j), NL = 2 * H + 1;
                wire [32*SW-1:0] pixels;  // the tree's leaves, SW bits each
                for (p = 0; p < 31; p = p + 1) begin : pos
                    if (p >= 15 - H && p <= 15 + H) begin : used
                        wire [8*C-1:0] cand;  // the band's lines at this position
                        for (kk = 0; kk < C; kk = kk + 1) begin : line
                            if (in_disc(j * C + kk, p)) begin : in
                                assign cand[8*kk+:8] = win[8*(31*(j*C+kk)+p)+:8];
                            end else begin : out
                                assign cand[8*kk+:8] = 8'd0;
                            end
                        end
                        wire [7:0] px = cand[8*k0+:8];  // the C:1 multiplexer
                        assign pixels[SW*(p-15+H)+:SW] = {{(SW - 8) {1'b0}}, px};
                    end
                end
                assign pixels[32*SW-1:SW*NL] = {(32 - NL) * SW{1'b0}};
                // Level t of the tree: pairs of level t - 1 summed (8 + t - 1 bits in, 8 + t out).
                for (t = 1; t <= LV; t = t + 1) begin : lvl
                    wire [32*SW-1:0] sums;
                    wire [32*SW-1:0] below;
                    if (t == 1) begin : leaves
                        assign below = pixels;
                    end else begin : inner
                        assign below = lvl[t-1].sums;
                    end
                    for (i = 0; i < 32; i = i + 1) begin : node
                        if (2 * i + 1 < ((NL + (1 << (t - 1)) - 1) >> (t - 1))) begin : add
                            wire [7+t:0] s;
                            carry_adder #(.W(7 + t)) add (.a(below[SW*(2*i)+:7+t]), .b(below[SW*(2*i+1)+:7+t]), .s(s));
                            if (8 + t < SW) begin : pad
                                assign sums[SW*i+:SW] = {{(SW - 8 - t) {1'b0}}, s};
                            end else begin : full
                                assign sums[SW*i+:SW] = s;
                            end
                        end else if (2 * i < ((NL + (1 << (t - 1)) - 1) >> (t - 1))) begin : up
                            assign sums[SW*i+:SW] = below[SW*(2*i)+:SW];
                        end else begin : none
                            assign sums[SW*i+:SW] = {SW{1'b0}};
                        end
                    end
                end
                always @(posedge clk) lsum[j] <= lvl[LV].sums[SW-1:0];
            end

            // Stage 2: the slice's weighted sum, modulo 2^32 (the low MW bits are kept).
            reg [31:0] weighted, total;
            integer s;
            always @* begin
                weighted = 32'd0;
                total = 32'd0;
                for (s = 0; s < G; s = s + 1) begin
                    weighted = weighted + (s * C - 15) * {{(32 - SW) {1'b0}}, lsum[s]};
                    total = total + {{(32 - SW) {1'b0}}, lsum[s]};
                end
                weighted = weighted + {{(32 - KW) {1'b0}}, k1} * total;
            end
            always @(posedge clk)
                if (step1) moment <= (k1 == {KW{1'b0}} ? {MW{1'b0}} : moment) + weighted[MW-1:0];
        end
    endgenerate
    assign m01 = axis[0].moment;
    assign m10 = axis[1].moment;
endmodule
`default_nettype wire
