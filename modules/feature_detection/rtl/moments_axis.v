// Moments unit, one axis (moments_unit.v has the whole description): the sum over the 31 lines l
// of the radius-15 disc of (l - 15) times the sum of the disc's pixels on line l, folded by C
// into C slices, a slot per line a clock. RB1 as it is (lines = rows) gives m01, its transpose m10.
// A module of its own so that hierarchical synthesis (-noflatten) maps the one axis once.
`default_nettype none
module moments_axis #(
    parameter integer C  = 1,                       // clocks a feature: the folding factor
    parameter integer MW = 21,                      // moment width
    parameter integer KW = (C > 1) ? $clog2(C) : 1  // slice index bits (derived)
) (
    input  wire               clk,
    input  wire [31*31*8-1:0] win,    // line l, position p (0..30 each): bits (31 l + p) 8 +: 8
    input  wire [KW-1:0]      k0,     // the slice stage 1 reads this clock
    input  wire [KW-1:0]      k1,     // the slice stage 2 holds
    input  wire               step1,  // stage 2 holds a slice
    output reg  [MW-1:0]      moment  // two's complement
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

    reg [SW-1:0] lsum[0:G-1];  // stage 1: the slots' line sums

    genvar j, p, kk, t, i;
    generate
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
    endgenerate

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
endmodule
`default_nettype wire
